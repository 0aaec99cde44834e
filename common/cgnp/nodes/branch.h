#ifndef CGNP_CGNP_NODES_BRANCH_H_
#define CGNP_CGNP_NODES_BRANCH_H_

#include "cgnp/node_types.h"

namespace cgnp {

// Judgement that always follows connection `take`: a judgement whose outcome is fixed, for
// worked examples (configs/examples/cgnp_example.textproto) and tests of the executor.
class Branch : public Node {
 public:
  static std::unique_ptr<Node> Build(const pb::Node& proto, const BuildContext& ctx);

  std::string_view type_name() const override { return "Branch"; }
  int Execute(ExecutionContext&) override { return take_; }
  void WriteType(pb::Node& out, bool) const override { out.mutable_branch()->set_take(take_); }
  std::unique_ptr<Node> Clone() const override { return std::make_unique<Branch>(*this); }

 private:
  explicit Branch(int take) : take_(take) {}
  int take_;
};

}  // namespace cgnp

#endif  // CGNP_CGNP_NODES_BRANCH_H_
