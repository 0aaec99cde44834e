#include "cgnp/nodes/if_statement.h"

#include <cmath>

#include "util/input_error.h"

namespace cgnp {

std::unique_ptr<Node> IfStatement::Build(const pb::Node& node, const BuildContext& ctx) {
  const pb::IfStatement& proto = node.if_statement();
  const auto variable = FindVariable(proto.variable());
  if (!variable)
    throw InputError(ctx.Where() + ".if_statement.variable: unknown variable '" +
                     proto.variable() + "' (known: " + VariableNames() + ")");
  if (!std::isfinite(proto.compare()))
    throw InputError(ctx.Where() + ".if_statement.compare: not a finite number");
  if (!pb::IfStatement::Comparison_IsValid(proto.comparison()))
    throw InputError(ctx.Where() + ".if_statement.comparison: must be LESS or GREATER");
  if (!pb::Target_IsValid(proto.target()))
    throw InputError(ctx.Where() + ".if_statement.target: unknown target");
  if (proto.optimize_variable() && !proto.has_compare_alleles())
    throw InputError(ctx.Where() + ".if_statement: optimize_variable needs compare_alleles, "
                     "since the variables' ranges differ");
  AlleleSet alleles = proto.has_compare_alleles()
      ? AlleleSet::FromProto(proto.compare_alleles(), ctx.Where() + ".if_statement.compare_alleles")
      : DefaultCompareAlleles(*variable);
  return std::unique_ptr<Node>(new IfStatement(proto, *variable, std::move(alleles)));
}

IfStatement::IfStatement(const pb::IfStatement& proto, VariableId variable,
                         AlleleSet compare_alleles)
    : proto_(proto), variable_(variable), comparison_(proto.comparison()),
      compare_(proto.compare()), compare_alleles_(std::move(compare_alleles)) {}

int IfStatement::Execute(ExecutionContext& ctx) {
  const double value = ctx.env.Read(variable_, Rebind(proto_.target(), ctx.target));
  const bool holds = comparison_ == pb::IfStatement::LESS ? value < compare_ : value > compare_;
  return holds ? 0 : 1;
}

void IfStatement::VisitDataGenes(GeneVisitor& visitor, const std::string& prefix) {
  if (proto_.optimize_variable())
    visitor.Gene(prefix + "variable", AlleleSet::Integers(0, static_cast<int>(Variables().size()) - 1),
                 variable_);
  if (!proto_.has_optimize_comparison() || proto_.optimize_comparison())
    visitor.Gene(prefix + "comparison", AlleleSet::Integers(0, 1), comparison_);
  if (!proto_.has_optimize_compare() || proto_.optimize_compare())
    visitor.Gene(prefix + "compare", compare_alleles_, compare_);
}

void IfStatement::WriteType(pb::Node& out, bool) const {
  pb::IfStatement* proto = out.mutable_if_statement();
  *proto = proto_;
  proto->set_variable(std::string(Variable(variable_).name));
  proto->set_comparison(static_cast<pb::IfStatement::Comparison>(comparison_));
  proto->set_compare(compare_);
}

}  // namespace cgnp
