#include "cgnp/nodes/fuzzy_fast_path.h"

#include <fl/Headers.h>

namespace cgnp {
namespace {

// Flattens an antecedent into its propositions if it is `p1 and p2 and ...` of plain
// propositions on input variables; false otherwise.
bool Conjunction(const fl::Expression* e, const fl::Engine& engine, std::vector<const fl::Proposition*>& out) {
  if (!e) return false;
  if (e->type() == fl::Expression::Proposition) {
    const auto* p = static_cast<const fl::Proposition*>(e);
    if (!p->hedges.empty() || !p->term || !dynamic_cast<const fl::InputVariable*>(p->variable)) return false;
    out.push_back(p);
    return true;
  }
  const auto* op = static_cast<const fl::Operator*>(e);
  return op->name == fl::Rule::andKeyword() && Conjunction(op->left, engine, out) && Conjunction(op->right, engine, out);
}

int IndexOf(const std::vector<fl::InputVariable*>& v, const fl::Variable* x) {
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i] == x) return static_cast<int>(i);
  return -1;
}
int IndexOf(const std::vector<fl::OutputVariable*>& v, const fl::Variable* x) {
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i] == x) return static_cast<int>(i);
  return -1;
}

bool PlainOutput(const fl::OutputVariable* o) {
  const auto* sum = dynamic_cast<const fl::WeightedSum*>(o->getDefuzzifier());
  return o->isEnabled() && sum && sum->getType() != fl::WeightedDefuzzifier::Tsukamoto && !o->getAggregation() &&
         !o->isLockPreviousValue();
}

// fuzzylite's Op::min: NaN gives way to the other operand.
double Min(double a, double b) {
  if (a != a) return b;
  if (b != b) return a;
  return a < b ? a : b;
}

}  // namespace

std::unique_ptr<FuzzyFastPath> FuzzyFastPath::Compile(const fl::Engine& engine) {
  if (engine.numberOfRuleBlocks() != 1) return nullptr;
  const fl::RuleBlock* block = engine.getRuleBlock(0);
  if (!block->isEnabled()) return nullptr;
  if (block->getActivation() && !dynamic_cast<const fl::General*>(block->getActivation())) return nullptr;
  const auto& inputs = engine.inputVariables();
  const auto& outputs = engine.outputVariables();
  auto path = std::unique_ptr<FuzzyFastPath>(new FuzzyFastPath);
  for (const fl::InputVariable* in : inputs) {
    if (!in->isEnabled()) return nullptr;
    path->input_ranges_.push_back({in->getMinimum(), in->getMaximum(), in->isLockValueInRange()});
  }
  for (const fl::OutputVariable* out : outputs) {
    if (!PlainOutput(out)) return nullptr;
    path->output_ranges_.push_back({out->getMinimum(), out->getMaximum(), out->isLockValueInRange()});
    path->defaults_.push_back(out->getDefaultValue());
  }
  for (const fl::Rule* rule : block->rules()) {
    if (!rule->isEnabled() || !rule->isLoaded()) return nullptr;
    std::vector<const fl::Proposition*> props;
    if (!Conjunction(rule->getAntecedent()->getExpression(), engine, props)) return nullptr;
    if (props.size() > 1 && !dynamic_cast<const fl::Minimum*>(block->getConjunction())) return nullptr;
    Rule r{rule->getWeight(), {}, {}};
    for (const fl::Proposition* p : props) r.antecedent.push_back({IndexOf(inputs, p->variable), p->term});
    for (const fl::Proposition* c : rule->getConsequent()->conclusions()) {
      const auto* constant = dynamic_cast<const fl::Constant*>(c->term);
      const int o = IndexOf(outputs, c->variable);
      if (!c->hedges.empty() || !constant || o < 0) return nullptr;
      r.consequent.push_back({o, constant->getValue()});
    }
    path->rules_.push_back(std::move(r));
  }
  return path;
}

void FuzzyFastPath::Process(const std::vector<double>& raw, std::vector<double>& outputs) const {
  // Input values as InputVariable::setValue stores them.
  double inputs[16];
  for (size_t i = 0; i < input_ranges_.size() && i < 16; ++i) {
    const Range& r = input_ranges_[i];
    inputs[i] = r.lock ? fl::Op::bound(raw[i], r.min, r.max) : raw[i];
  }
  outputs.assign(output_ranges_.size(), 0.0);
  std::vector<bool> activated(output_ranges_.size(), false);
  for (const Rule& rule : rules_) {
    // Antecedent::activationDegree, then Rule::activateWith and Rule::trigger.
    double degree = rule.antecedent[0].term->membership(inputs[rule.antecedent[0].input]);
    for (size_t k = 1; k < rule.antecedent.size(); ++k)
      degree = Min(degree, rule.antecedent[k].term->membership(inputs[rule.antecedent[k].input]));
    degree = rule.weight * degree;
    if (!fl::Op::isGt(degree, 0.0)) continue;
    // WeightedSum over the activated terms in the order they were added: w x z, z = the constant.
    for (const Conclusion& c : rule.consequent) {
      outputs[c.output] += degree * c.value;
      activated[c.output] = true;
    }
  }
  for (size_t o = 0; o < outputs.size(); ++o) {
    if (!activated[o]) outputs[o] = defaults_[o];
    const Range& r = output_ranges_[o];
    if (r.lock) outputs[o] = fl::Op::bound(outputs[o], r.min, r.max);
  }
}

}  // namespace cgnp
