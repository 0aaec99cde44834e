#include "dashboard/acting_node.h"

#include <utility>

namespace cgnp {

std::string ActingNode::PathOf(int layer, int node) const {
  std::string path;
  for (int l = 1; l < layer && l - 1 < static_cast<int>(entered_.size()); ++l)
    path += "nodes[" + std::to_string(entered_[l - 1]) + "].network.";
  return path + "nodes[" + std::to_string(node) + "]";
}

void ActingNode::Step(TraceAction action, int layer, int node, int /*repeats_left*/, Ticks /*time_left*/) {
  if (layer < 1) return;
  switch (action) {
    case TraceAction::kBegin:
      execution_.executed = true;
      entered_.clear();
      break;
    case TraceAction::kJudge:
      execution_.ran.push_back(PathOf(layer, node));
      break;
    case TraceAction::kProcess:
      entered_.resize(static_cast<std::size_t>(layer - 1), 0);
      execution_.ran.push_back(PathOf(layer, node));
      execution_.acted = execution_.ran.back();
      entered_.push_back(node);
      break;
    case TraceAction::kNewLayer:
    case TraceAction::kTransition:
      break;
  }
}

ActingNode::Execution ActingNode::Take() { return std::exchange(execution_, Execution{}); }

}  // namespace cgnp
