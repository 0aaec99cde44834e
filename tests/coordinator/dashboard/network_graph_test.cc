// NetworkGraph: a network's levels as the run page draws them, worded as the Graphviz
// pictures are (report/node_label.h), counted as DescribeNetwork counts.
#include "dashboard/network_graph.h"

#include <gtest/gtest.h>

#include "cgnp/describe.h"
#include "cgnp/network_io.h"
#include "command_runner.h"
#include "report/node_label.h"

namespace cgnp {
namespace {

using nlohmann::json;

// The keeper stage's pinned best network (keeper_home's nodes): four nested networks inside,
// pursuit to the keeper line, rotation, defending and pursuit to the line's middle.
std::unique_ptr<Network> Keeper() { return LoadNetwork(testing::Source("tests/data/golden/keeper/best.textproto")); }

int Count(const json& level) {
  int n = 0;
  for (const json& node : level["nodes"]) n += 1 + (node.contains("network") ? Count(node["network"]) : 0);
  return n;
}

TEST(NetworkGraphTest, HasEveryNodeOnceNestedOnesInsideTheirNetworksNode) {
  const auto network = Keeper();
  const json graph = NetworkGraph(*network);
  EXPECT_EQ(graph["node_count"], DescribeNetwork(*network)["node_count"]);
  EXPECT_EQ(Count(graph), graph["node_count"].get<int>());
  ASSERT_EQ(graph["nodes"].size(), static_cast<std::size_t>(network->size()));
  EXPECT_EQ(graph["start"], network->start());
  int nested = 0;
  for (int i = 0; i < network->size(); ++i) {
    const json& node = graph["nodes"][i];
    EXPECT_EQ(node["path"], "nodes[" + std::to_string(i) + "]");
    EXPECT_EQ(node["label"], report::NodeLabel(network->node(i), i));
    EXPECT_EQ(node["kind"], network->node(i).is_judgement() ? "judgement" : "processing");
    if (const Network* inner = network->node(i).nested()) {
      ++nested;
      EXPECT_EQ(node["shade"], "network");
      ASSERT_EQ(node["network"]["nodes"].size(), static_cast<std::size_t>(inner->size()));
      EXPECT_EQ(node["network"]["nodes"][0]["path"], "nodes[" + std::to_string(i) + "].network.nodes[0]");
      EXPECT_EQ(node["network"]["start"], inner->start());
    } else {
      EXPECT_FALSE(node.contains("network"));
    }
  }
  EXPECT_EQ(nested, 4);
}

TEST(NetworkGraphTest, LabelsAnIfStatementsConnectionsTrueAndFalse) {
  const auto network = Keeper();
  const json graph = NetworkGraph(*network);
  bool seen = false;
  for (const json& node : graph["nodes"]) {
    if (node["type"] != "IfStatement") continue;
    seen = true;
    EXPECT_EQ(node["kind"], "judgement");
    EXPECT_EQ(node["shade"], "judgement");
    ASSERT_EQ(node["connections"].size(), 2u);
    EXPECT_EQ(node["connections"][0]["label"], "true");
    EXPECT_EQ(node["connections"][1]["label"], "false");
  }
  EXPECT_TRUE(seen);
}

// The values "Try a change" edits, as the node has them (the pinned keeper's node 1:
// RobotLeftGoalDistance > 40; its pursuit's node 1 spins at 0.761).
TEST(NetworkGraphTest, GivesTheValuesThePageEdits) {
  const json graph = NetworkGraph(*Keeper());
  EXPECT_EQ(graph["nodes"][1]["values"],
            json({{"variable", "RobotLeftGoalDistance"}, {"comparison", "GREATER"}, {"compare", 40.0}}));
  const json& spin = graph["nodes"][0]["network"]["nodes"][1];
  EXPECT_EQ(spin["values"]["movement"], "ROTATE");
  EXPECT_DOUBLE_EQ(spin["values"]["speed_left"].get<double>(), 0.761);
  EXPECT_EQ(graph["nodes"][0]["values"], json::object()) << "a nested network: nothing but repeats and connections";
}

}  // namespace
}  // namespace cgnp
