#ifndef CGNP_CGNP_NODES_SUB_NETWORK_H_
#define CGNP_CGNP_NODES_SUB_NETWORK_H_

#include <vector>

#include "cgnp/network.h"
#include "cgnp/node_types.h"

namespace cgnp {

// Processing: a nested CGNP network (Section 6.2.1). It costs exactly the whole allowance,
// runs one execution of its own with a fresh allowance each time its parent runs it, and
// restarts from its start node whenever it becomes the current node of its parent. Its genes
// join the parent's genome only when `optimize` is set (pre-trained networks stay fixed). A
// target other than TARGET_INHERIT re-binds what TargetAngle, AbsTargetAngle and
// TargetDistance refer to for the whole subtree (the keeper pursues its line, not the ball).
//
// A pre-trained node may also hold alternatives (the other GA seeds of the stage it came
// from); then its one data gene, "network.choice", says which of them runs: the stage that
// nests them picks, by its own training fitness, the network that serves it best, instead of
// the one that was best at its own stage's task.
class SubNetwork : public Node {
 public:
  static std::unique_ptr<Node> Build(const pb::Node& proto, const BuildContext& ctx);

  SubNetwork(const SubNetwork& other) = default;

  std::string_view type_name() const override { return "Network"; }
  int Execute(ExecutionContext& ctx) override;
  void Reset() override { chosen().Reset(); }
  void VisitDataGenes(GeneVisitor& visitor, const std::string& prefix) override;
  void WriteType(pb::Node& out, bool inline_files) const override;
  std::unique_ptr<Node> Clone() const override { return std::make_unique<SubNetwork>(*this); }
  const Network* nested() const override { return &networks_[choice_]; }
  const Network* nested_genome() const override { return proto_.optimize() ? &networks_[0] : nullptr; }

 private:
  SubNetwork(const pb::SubNetwork& proto, std::vector<Network> networks, int choice);

  Network& chosen() { return networks_[choice_]; }

  pb::SubNetwork proto_;            // flags and file references; inline networks are not kept
  std::vector<Network> networks_;   // the source, then each distinct alternative
  int choice_ = 0;                  // the index in networks_ that runs
};

}  // namespace cgnp

#endif  // CGNP_CGNP_NODES_SUB_NETWORK_H_
