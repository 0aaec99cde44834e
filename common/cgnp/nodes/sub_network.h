#ifndef CGNP_CGNP_NODES_SUB_NETWORK_H_
#define CGNP_CGNP_NODES_SUB_NETWORK_H_

#include "cgnp/network.h"
#include "cgnp/node_types.h"

namespace cgnp {

// Processing: a nested CGNP network (Section 6.2.1). It costs exactly the whole allowance,
// runs one execution of its own with a fresh allowance each time its parent runs it, and
// restarts from its start node whenever it becomes the current node of its parent. Its genes
// join the parent's genome only when `optimize` is set (pre-trained networks stay fixed). A
// target other than TARGET_INHERIT re-binds what TargetAngle, AbsTargetAngle and
// TargetDistance refer to for the whole subtree (the keeper pursues its line, not the ball).
class SubNetwork : public Node {
 public:
  static std::unique_ptr<Node> Build(const pb::Node& proto, const BuildContext& ctx);

  SubNetwork(const SubNetwork& other) = default;

  std::string_view type_name() const override { return "Network"; }
  int Execute(ExecutionContext& ctx) override;
  void Reset() override { network_.Reset(); }
  void VisitDataGenes(GeneVisitor& visitor, const std::string& prefix) override;
  void WriteType(pb::Node& out, bool inline_files) const override;
  std::unique_ptr<Node> Clone() const override { return std::make_unique<SubNetwork>(*this); }
  const Network* nested() const override { return &network_; }

 private:
  SubNetwork(const pb::SubNetwork& proto, Network network);

  pb::SubNetwork proto_;   // flags and the file reference; the inline network is not kept
  Network network_;
};

}  // namespace cgnp

#endif  // CGNP_CGNP_NODES_SUB_NETWORK_H_
