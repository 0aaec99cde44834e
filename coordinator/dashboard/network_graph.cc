#include "dashboard/network_graph.h"

#include "report/node_label.h"

namespace cgnp {
namespace {

using nlohmann::json;

const char* ShadeName(report::NodeShade shade) {
  switch (shade) {
    case report::NodeShade::kJudgement: return "judgement";
    case report::NodeShade::kWheels: return "wheels";
    case report::NodeShade::kFuzzy: return "fuzzy";
    case report::NodeShade::kNetwork: break;
  }
  return "network";
}

// What "Try a change" edits (network_edits.h), as the node has it now.
json Values(const pb::Node& type) {
  if (type.has_if_statement()) {
    const pb::IfStatement& n = type.if_statement();
    return {{"variable", n.variable()}, {"comparison", pb::IfStatement::Comparison_Name(n.comparison())},
            {"compare", n.compare()}};
  }
  if (type.has_set_wheels()) {
    const pb::SetWheels& n = type.set_wheels();
    return {{"movement", pb::SetWheels::Movement_Name(n.movement())}, {"speed_left", n.speed_left()},
            {"speed_right", n.speed_right()}};
  }
  if (type.has_branch()) return {{"take", type.branch().take()}};
  return json::object();
}

// One level; `reached`: whether the level's network is reached from the top's start.
json Level(const Network& network, const std::string& prefix, bool reached, int& count) {
  const std::vector<bool> reachable = network.Reachable();
  json nodes = json::array();
  for (int i = 0; i < network.size(); ++i) {
    const Node& node = network.node(i);
    const pb::Node type = report::TypeOf(node);
    const std::string path = prefix + "nodes[" + std::to_string(i) + "]";
    const auto& targets = node.common.connections;
    json connections = json::array();
    for (std::size_t k = 0; k < targets.size(); ++k)
      connections.push_back(
          {{"to", targets[k]},
           {"label", report::ConnectionLabel(type, static_cast<int>(k), static_cast<int>(targets.size()))}});
    json entry = {{"index", i},
                  {"path", path},
                  {"type", node.type_name()},
                  {"kind", node.is_judgement() ? "judgement" : "processing"},
                  {"shade", ShadeName(report::ShadeOf(type))},
                  {"label", report::NodeLabel(node, i)},
                  {"repeats", node.common.repeats},
                  {"values", Values(type)},
                  {"reachable", reached && reachable[i]},
                  {"connections", std::move(connections)}};
    ++count;
    if (const Network* nested = node.nested())
      entry["network"] = Level(*nested, path + ".network.", reached && reachable[i], count);
    nodes.push_back(std::move(entry));
  }
  return {{"name", network.name()}, {"start", network.start()}, {"nodes", std::move(nodes)}};
}

}  // namespace

json NetworkGraph(const Network& network) {
  int count = 0;
  json graph = Level(network, "", true, count);
  graph["node_count"] = count;
  return graph;
}

}  // namespace cgnp
