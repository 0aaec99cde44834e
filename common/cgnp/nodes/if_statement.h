#ifndef CGNP_CGNP_NODES_IF_STATEMENT_H_
#define CGNP_CGNP_NODES_IF_STATEMENT_H_

#include "cgnp/node_types.h"

namespace cgnp {

// Judgement: IF (variable comparison compare) follows connection 0, else connection 1.
// Genes (each when optimised): the variable (off by default, as in the thesis's
// experiments; then `compare_alleles` must be given), the comparison (< or >), and compare
// (by default over the variable's range in its step, from the registry).
class IfStatement : public Node {
 public:
  static std::unique_ptr<Node> Build(const pb::Node& proto, const BuildContext& ctx);

  std::string_view type_name() const override { return "IfStatement"; }
  int Execute(ExecutionContext& ctx) override;
  void VisitDataGenes(GeneVisitor& visitor, const std::string& prefix) override;
  void WriteType(pb::Node& out, bool inline_files) const override;
  std::unique_ptr<Node> Clone() const override { return std::make_unique<IfStatement>(*this); }

 private:
  IfStatement(const pb::IfStatement& proto, VariableId variable, AlleleSet compare_alleles);

  pb::IfStatement proto_;      // flags and given allele set, as in the file
  int variable_;               // a VariableId
  int comparison_;             // pb::IfStatement::Comparison
  double compare_;
  AlleleSet compare_alleles_;
};

}  // namespace cgnp

#endif  // CGNP_CGNP_NODES_IF_STATEMENT_H_
