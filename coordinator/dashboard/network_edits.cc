#include "dashboard/network_edits.h"

#include <cmath>
#include <string>
#include <vector>

#include "util/input_error.h"

namespace cgnp {
namespace {

using nlohmann::json;

constexpr char kFields[] = "node, compare, comparison, speed_left, speed_right, take, repeats, connections";

// The node indices of a path: "nodes[2].network.nodes[0]" -> {2, 0}; empty when it is not one.
std::vector<int> PathIndices(const std::string& path) {
  std::vector<int> indices;
  std::size_t at = 0;
  while (true) {
    if (path.compare(at, 6, "nodes[") != 0) return {};
    const std::size_t close = path.find(']', at + 6);
    const std::string digits = path.substr(at + 6, close == std::string::npos ? 0 : close - at - 6);
    if (digits.empty() || digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos) return {};
    indices.push_back(std::stoi(digits));
    at = close + 1;
    if (at == path.size()) return indices;
    if (path.compare(at, 9, ".network.") != 0) return {};
    at += 9;
  }
}

// The node `path` names in `network`.
pb::Node& NodeAt(pb::Network& network, const std::string& path, const std::string& where) {
  const std::vector<int> indices = PathIndices(path);
  if (indices.empty())
    throw InputError(where + ": \"" + path + "\" is not a node's path (nodes[2], nodes[2].network.nodes[0])");
  pb::Network* level = &network;
  std::string walked;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    walked += (k == 0 ? "" : ".network.") + std::string("nodes[") + std::to_string(indices[k]) + "]";
    if (indices[k] >= level->nodes_size())
      throw InputError(where + ": " + walked + ": the network has " + std::to_string(level->nodes_size()) + " nodes" +
                       (level->nodes_size() > 0 ? " (0.." + std::to_string(level->nodes_size() - 1) + ")" : ""));
    pb::Node& node = *level->mutable_nodes(indices[k]);
    if (k + 1 == indices.size()) return node;
    if (!node.has_network() || !node.network().has_inline_())
      throw InputError(where + ": " + walked + " is not a nested network");
    level = node.mutable_network()->mutable_inline_();
  }
  return *level->mutable_nodes(indices.back());   // not reached: the loop returns
}

double Number(const json& value, const std::string& where) {
  if (!value.is_number() || !std::isfinite(value.get<double>())) throw InputError(where + ": must be a finite number");
  return value.get<double>();
}

double Speed(const json& value, const std::string& where) {
  const double speed = value.is_number() ? value.get<double>() : NAN;
  if (!(speed >= -1 && speed <= 1)) throw InputError(where + ": must be a number in [-1, 1]");
  return speed;
}

int WholeInRange(const json& value, const std::string& where, int min) {
  if (!value.is_number_integer() || value.get<long long>() < min || value.get<long long>() > 1000000)
    throw InputError(where + ": must be a whole number from " + std::to_string(min) + " to 1000000");
  return value.get<int>();
}

// The node's type message the field belongs to, or an InputError saying it has none.
void NeedType(const pb::Node& node, pb::Node::TypeCase type, const char* type_name, const std::string& where) {
  if (node.type_case() != type) throw InputError(where + ": only a " + type_name + " node has it");
}

void SetConnections(pb::Node& node, const json& value, const std::string& where) {
  if (!value.is_array() || value.size() != static_cast<std::size_t>(node.connections_size()))
    throw InputError(where + ": must be an array of " + std::to_string(node.connections_size()) +
                     " node indices (as many as the node has)");
  for (std::size_t k = 0; k < value.size(); ++k)
    node.set_connections(static_cast<int>(k), WholeInRange(value[k], where + "[" + std::to_string(k) + "]", 0));
}

void SetField(pb::Node& node, const std::string& key, const json& value, const std::string& where) {
  if (key == "compare") {
    NeedType(node, pb::Node::kIfStatement, "IfStatement", where);
    node.mutable_if_statement()->set_compare(Number(value, where));
  } else if (key == "comparison") {
    NeedType(node, pb::Node::kIfStatement, "IfStatement", where);
    if (value != "LESS" && value != "GREATER") throw InputError(where + ": must be \"LESS\" or \"GREATER\"");
    node.mutable_if_statement()->set_comparison(value == "LESS" ? pb::IfStatement::LESS : pb::IfStatement::GREATER);
  } else if (key == "speed_left") {
    NeedType(node, pb::Node::kSetWheels, "SetWheels", where);
    node.mutable_set_wheels()->set_speed_left(Speed(value, where));
  } else if (key == "speed_right") {
    NeedType(node, pb::Node::kSetWheels, "SetWheels", where);
    if (node.set_wheels().movement() != pb::SetWheels::NORMAL)
      throw InputError(where + ": this node's movement is not NORMAL, so its right wheel follows the left: edit speed_left");
    node.mutable_set_wheels()->set_speed_right(Speed(value, where));
  } else if (key == "take") {
    NeedType(node, pb::Node::kBranch, "Branch", where);
    node.mutable_branch()->set_take(WholeInRange(value, where, 0));
  } else if (key == "repeats") {
    node.set_repeats(WholeInRange(value, where, 1));
  } else if (key == "connections") {
    SetConnections(node, value, where);
  } else {
    throw InputError(where + ": not a field the page edits (" + kFields + ")");
  }
}

}  // namespace

pb::Network EditNetwork(pb::Network network, const json& edits) {
  if (!edits.is_array()) throw InputError("edits: must be an array of {\"node\": PATH, field: value} objects");
  if (edits.size() > kMaxNetworkEdits)
    throw InputError("edits: " + std::to_string(edits.size()) + " edits, at most " + std::to_string(kMaxNetworkEdits));
  for (std::size_t i = 0; i < edits.size(); ++i) {
    const std::string where = "edits[" + std::to_string(i) + "]";
    const json& edit = edits[i];
    if (!edit.is_object() || !edit.contains("node") || !edit["node"].is_string())
      throw InputError(where + ": must be an object naming its node (\"node\": \"nodes[2]\")");
    if (edit.size() < 2) throw InputError(where + ": changes nothing (give one of " + std::string(kFields).substr(6) + ")");
    pb::Node& node = NodeAt(network, edit["node"].get<std::string>(), where + ".node");
    for (const auto& [key, value] : edit.items())
      if (key != "node") SetField(node, key, value, where + "." + key);
  }
  return network;
}

}  // namespace cgnp
