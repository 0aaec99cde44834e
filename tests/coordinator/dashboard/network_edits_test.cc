// EditNetwork: the run page's edits of a network's nodes applied to its file form, each
// field where it belongs (nested nodes too), and every malformed edit an InputError naming
// its place.
#include "dashboard/network_edits.h"

#include <gtest/gtest.h>

#include "cgnp/network_io.h"
#include "command_runner.h"
#include "util/input_error.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

using nlohmann::json;

// The thesis's worked example: Branch nodes and NORMAL SetWheels, three layers.
pb::Network Example() {
  const std::string file = testing::Source("configs/examples/cgnp_example.textproto");
  return ParseNetworkText(ReadFile(file), file);
}

// The keeper stage's pinned best network: IfStatements and ROTATE SetWheels.
pb::Network Keeper() {
  const std::string file = testing::Source("tests/data/golden/keeper/best.textproto");
  return ParseNetworkText(ReadFile(file), file);
}

// The message of the InputError that EditNetwork throws for `edits`, "" when none.
std::string Refusal(const pb::Network& network, const json& edits) {
  try {
    EditNetwork(network, edits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(NetworkEditsTest, SetsEachFieldOnItsNodeAndNothingElse) {
  const pb::Network keeper = Keeper();
  const pb::Network edited = EditNetwork(keeper, json::parse(R"([
      {"node": "nodes[1]", "compare": 120.5, "comparison": "LESS", "connections": [2, 0]},
      {"node": "nodes[0].network.nodes[1]", "speed_left": -0.25, "repeats": 5}])"));
  pb::Network expected = keeper;
  pb::IfStatement* judgement = expected.mutable_nodes(1)->mutable_if_statement();
  judgement->set_compare(120.5);
  judgement->set_comparison(pb::IfStatement::LESS);
  expected.mutable_nodes(1)->set_connections(0, 2);
  expected.mutable_nodes(1)->set_connections(1, 0);
  pb::Node* wheels = expected.mutable_nodes(0)->mutable_network()->mutable_inline_()->mutable_nodes(1);
  wheels->mutable_set_wheels()->set_speed_left(-0.25);
  wheels->set_repeats(5);
  EXPECT_EQ(NetworkToText(edited), NetworkToText(expected));
  EXPECT_NE(NetworkToText(edited), NetworkToText(keeper));

  const pb::Network example = EditNetwork(Example(), json::parse(R"([
      {"node": "nodes[0]", "take": 1},
      {"node": "nodes[1].network.nodes[0]", "speed_right": 1, "speed_left": -1},
      {"node": "nodes[1].network.nodes[0]", "speed_right": 0.75}])"));
  EXPECT_EQ(example.nodes(0).branch().take(), 1);
  const pb::SetWheels& both = example.nodes(1).network().inline_().nodes(0).set_wheels();
  EXPECT_EQ(both.speed_left(), -1);
  EXPECT_EQ(both.speed_right(), 0.75) << "the later edit wins";
  EXPECT_EQ(NetworkToText(EditNetwork(Example(), json::array())), NetworkToText(Example()));
}

TEST(NetworkEditsTest, RefusesEveryMalformedEditNamingItsPlace) {
  const pb::Network keeper = Keeper();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"node": "nodes[1]"})", "edits: must be an array"},
      {R"([3])", "edits[0]: must be an object naming its node"},
      {R"([{"compare": 3}])", "edits[0]: must be an object naming its node"},
      {R"([{"node": "nodes[1]"}])", "edits[0]: changes nothing"},
      {R"([{"node": "node[1]", "compare": 3}])", "edits[0].node: \"node[1]\" is not a node's path"},
      {R"([{"node": "nodes[1].", "compare": 3}])", "is not a node's path"},
      {R"([{"node": "nodes[-1]", "compare": 3}])", "is not a node's path"},
      {R"([{"node": "nodes[11]", "compare": 3}])", "edits[0].node: nodes[11]: the network has 11 nodes (0..10)"},
      {R"([{"node": "nodes[1].network.nodes[0]", "compare": 3}])", "edits[0].node: nodes[1] is not a nested network"},
      {R"([{"node": "nodes[0].network.nodes[7]", "compare": 3}])",
       "edits[0].node: nodes[0].network.nodes[7]: the network has 3 nodes (0..2)"},
      {R"([{"node": "nodes[1]", "speed_left": 0.5}])", "edits[0].speed_left: only a SetWheels node has it"},
      {R"([{"node": "nodes[0].network.nodes[1]", "compare": 1}])", "edits[0].compare: only a IfStatement node"},
      {R"([{"node": "nodes[1]", "compare": "40"}])", "edits[0].compare: must be a finite number"},
      {R"([{"node": "nodes[1]", "comparison": ">"}])", "edits[0].comparison: must be \"LESS\" or \"GREATER\""},
      {R"([{"node": "nodes[0].network.nodes[1]", "speed_left": 1.5}])", "edits[0].speed_left: must be a number in [-1, 1]"},
      {R"([{"node": "nodes[0].network.nodes[1]", "speed_right": 0.5}])",
       "edits[0].speed_right: this node's movement is not NORMAL"},
      {R"([{"node": "nodes[1]", "take": 1}])", "edits[0].take: only a Branch node has it"},
      {R"([{"node": "nodes[1]", "repeats": 0}])", "edits[0].repeats: must be a whole number from 1"},
      {R"([{"node": "nodes[1]", "repeats": 2.5}])", "edits[0].repeats: must be a whole number from 1"},
      {R"([{"node": "nodes[1]", "connections": [1]}])", "edits[0].connections: must be an array of 2 node indices"},
      {R"([{"node": "nodes[1]", "connections": [1, -1]}])", "edits[0].connections[1]: must be a whole number from 0"},
      {R"([{"node": "nodes[1]", "colour": "red"}])", "edits[0].colour: not a field the page edits (node, compare"},
      {R"([{"node": "nodes[1]", "compare": 1}, {"node": "nodes[2]", "compare": null}])",
       "edits[1].compare: must be a finite number"},
  };
  for (const auto& [edits, message] : cases)
    EXPECT_NE(Refusal(keeper, json::parse(edits)).find(message), std::string::npos)
        << edits << "\n  said: " << Refusal(keeper, json::parse(edits));
  json many = json::array();
  for (std::size_t i = 0; i <= kMaxNetworkEdits; ++i) many.push_back({{"node", "nodes[1]"}, {"compare", 1}});
  EXPECT_NE(Refusal(keeper, many).find("edits: 257 edits, at most 256"), std::string::npos) << Refusal(keeper, many);
}

}  // namespace
}  // namespace cgnp
