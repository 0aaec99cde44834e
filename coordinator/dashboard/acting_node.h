#ifndef CGNP_COORDINATOR_DASHBOARD_ACTING_NODE_H_
#define CGNP_COORDINATOR_DASHBOARD_ACTING_NODE_H_

#include <string>
#include <vector>

#include "cgnp/trace.h"

namespace cgnp {

// Follows the trace of a network's executions (cgnp/trace.h) and names the nodes they ran
// by DescribeNetwork's paths ("nodes[2]", "nodes[2].network.nodes[0]"): a row of layer L
// is about a node of the nested network the latest Process row of layer L - 1 entered.
class ActingNode : public TraceSink {
 public:
  // What the executions since the last Take ran, in order (judgements and processing nodes,
  // nested ones after their network's node), and the last processing node among them: the
  // one whose action the robot carries out ("" when none ran). `executed`: whether an
  // execution began at all.
  struct Execution {
    bool executed = false;
    std::string acted;
    std::vector<std::string> ran;
  };

  void Step(TraceAction action, int layer, int node, int repeats_left, Ticks time_left) override;
  Execution Take();

 private:
  std::string PathOf(int layer, int node) const;

  std::vector<int> entered_;   // per layer, the node whose nested network the next layer runs
  Execution execution_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_ACTING_NODE_H_
