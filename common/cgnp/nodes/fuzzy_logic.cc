#include "cgnp/nodes/fuzzy_logic.h"

#include <cmath>
#include <mutex>

#include <fl/Headers.h>

#include "util/input_error.h"

namespace cgnp {
namespace {

// fuzzylite logs to stderr (e.g. a backward-compatibility note on the thesis's fuzzylite 5
// keyword `accumulation`); our commands print JSON and CSV there is no place for it.
void QuietFuzzylite() {
  static std::once_flag once;
  std::call_once(once, [] { fl::fuzzylite::setLogging(false); });
}

std::unique_ptr<fl::Engine> ParseEngine(const std::string& fll, const std::string& where) {
  QuietFuzzylite();
  std::unique_ptr<fl::Engine> engine;
  try {
    engine.reset(fl::FllImporter().fromString(fll));
  } catch (const std::exception& e) {
    throw InputError(where + ": the FLL engine does not parse: " + e.what());
  }
  std::string status;
  if (!engine->isReady(&status)) throw InputError(where + ": the FLL engine is incomplete: " + status);
  return engine;
}

double Speed(const fl::OutputVariable* output) {
  const double v = output->getValue();
  return std::isfinite(v) ? v : 0.0;
}

}  // namespace

std::unique_ptr<Node> FuzzyLogic::Build(const pb::Node& node, const BuildContext& ctx) {
  const std::string where = ctx.Where() + ".fuzzy_logic.fll";
  std::unique_ptr<fl::Engine> engine = ParseEngine(node.fuzzy_logic().fll(), where);
  for (const fl::InputVariable* input : engine->inputVariables())
    if (!FindVariable(input->getName()))
      throw InputError(where + ": input '" + input->getName() +
                       "' is not an environment variable (known: " + VariableNames() + ")");
  for (const char* name : {"LeftWheel", "RightWheel"})
    if (!engine->hasOutputVariable(name))
      throw InputError(where + ": the engine needs an output variable " + name);
  return std::unique_ptr<Node>(new FuzzyLogic(node.fuzzy_logic(), std::move(engine)));
}

FuzzyLogic::FuzzyLogic(const pb::FuzzyLogic& proto, std::unique_ptr<fl::Engine> engine)
    : proto_(proto), engine_(std::move(engine)) {
  BindVariables();
}

FuzzyLogic::FuzzyLogic(const FuzzyLogic& other)
    : Node(other), proto_(other.proto_), engine_(other.engine_->clone()) {
  BindVariables();
}

FuzzyLogic::~FuzzyLogic() = default;

void FuzzyLogic::BindVariables() {
  inputs_.clear();
  for (fl::InputVariable* input : engine_->inputVariables())
    inputs_.emplace_back(input, *FindVariable(input->getName()));
  left_ = engine_->getOutputVariable("LeftWheel");
  right_ = engine_->getOutputVariable("RightWheel");
}

int FuzzyLogic::Execute(ExecutionContext& ctx) {
  const bool mirror = proto_.mirror_left_targets() && ctx.Read(var::kTargetAngle) < 0;
  for (auto& [input, id] : inputs_) {
    const double value = ctx.Read(id);
    input->setValue(mirror && id == var::kTargetAngle ? std::fabs(value) : value);
  }
  engine_->process();
  const double left = Speed(left_), right = Speed(right_);
  if (mirror) ctx.env.SetWheels(right, left);
  else ctx.env.SetWheels(left, right);
  return 0;
}

void FuzzyLogic::WriteType(pb::Node& out, bool) const { *out.mutable_fuzzy_logic() = proto_; }

}  // namespace cgnp
