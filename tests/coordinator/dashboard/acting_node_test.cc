// ActingNode: the nodes an execution ran, by path, from its trace rows.
#include "dashboard/acting_node.h"

#include <gtest/gtest.h>

namespace cgnp {
namespace {

TEST(ActingNodeTest, NamesNestedNodesByTheirNetworksNodeAndTheLastProcessingNodeActs) {
  ActingNode acting;
  acting.Step(TraceAction::kBegin, 1, 0, 1, kTicksPerAllowance);
  acting.Step(TraceAction::kJudge, 1, 0, 0, kTicksPerAllowance);
  acting.Step(TraceAction::kTransition, 1, 2, 1, kTicksPerAllowance);
  acting.Step(TraceAction::kProcess, 1, 2, 0, 0);            // a nested network
  acting.Step(TraceAction::kNewLayer, 2, 1, 1, kTicksPerAllowance);
  acting.Step(TraceAction::kJudge, 2, 1, 0, kTicksPerAllowance);
  acting.Step(TraceAction::kTransition, 2, 3, 1, kTicksPerAllowance);
  acting.Step(TraceAction::kProcess, 2, 3, 0, 0);            // its wheels
  acting.Step(TraceAction::kTransition, 2, 0, 1, 0);
  const ActingNode::Execution e = acting.Take();
  EXPECT_TRUE(e.executed);
  EXPECT_EQ(e.acted, "nodes[2].network.nodes[3]");
  EXPECT_EQ(e.ran, (std::vector<std::string>{"nodes[0]", "nodes[2]", "nodes[2].network.nodes[1]",
                                             "nodes[2].network.nodes[3]"}));
  // The next execution starts afresh; one that runs only judgements acts with nothing.
  acting.Step(TraceAction::kBegin, 1, 1, 1, kTicksPerAllowance);
  acting.Step(TraceAction::kJudge, 1, 1, 0, kTicksPerAllowance);
  const ActingNode::Execution next = acting.Take();
  EXPECT_EQ(next.acted, "");
  EXPECT_EQ(next.ran, std::vector<std::string>{"nodes[1]"});
  EXPECT_FALSE(acting.Take().executed);
}

}  // namespace
}  // namespace cgnp
