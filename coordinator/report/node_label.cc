#include "report/node_label.h"

#include <cstdio>
#include <sstream>
#include <vector>

#include "cgnp/network.h"
#include "cgnp/time_cost.h"

namespace cgnp::report {
namespace {

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::string TargetName(pb::Target target) {
  switch (target) {
    case pb::TARGET_BALL: return "the ball";
    case pb::TARGET_KEEPER_LINE: return "the keeper line";
    case pb::TARGET_NORTH: return "north";
    case pb::TARGET_LINE_CENTRE: return "the keeper line's middle";
    default: return "";
  }
}

// "Engine: X", "InputVariable: A", ... from an FLL text: the engine's name and variables.
std::string FuzzySummary(const pb::FuzzyLogic& fuzzy) {
  std::string engine;
  std::vector<std::string> inputs, outputs;
  std::stringstream in(fuzzy.fll());
  std::string line;
  auto value = [](const std::string& l, const std::string& key) {
    std::string v = l.substr(key.size());
    const auto b = v.find_first_not_of(" \t");
    const auto e = v.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : v.substr(b, e - b + 1);
  };
  while (std::getline(in, line)) {
    const auto b = line.find_first_not_of(" \t");
    if (b == std::string::npos) continue;
    line = line.substr(b);
    if (line.rfind("Engine:", 0) == 0) engine = value(line, "Engine:");
    else if (line.rfind("InputVariable:", 0) == 0) inputs.push_back(value(line, "InputVariable:"));
    else if (line.rfind("OutputVariable:", 0) == 0) outputs.push_back(value(line, "OutputVariable:"));
  }
  auto list = [](const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
    return text;
  };
  std::string text;
  if (!engine.empty()) text += "\nengine " + engine;
  if (!inputs.empty()) text += "\nin: " + list(inputs);
  if (!outputs.empty()) text += "\nout: " + list(outputs);
  if (fuzzy.mirror_left_targets()) text += "\nmirrored for targets on the left";
  return text;
}

// The type and the values inside the node.
std::string Contents(const Node& node, const pb::Node& type) {
  switch (type.type_case()) {
    case pb::Node::kIfStatement: {
      const pb::IfStatement& s = type.if_statement();
      const std::string target = TargetName(s.target());
      return "IfStatement\n" + s.variable() + (s.comparison() == pb::IfStatement::GREATER ? " > " : " < ") +
             Number(s.compare()) + (target.empty() ? "" : "\ntarget: " + target);
    }
    case pb::Node::kSetWheels: {
      const pb::SetWheels& s = type.set_wheels();
      std::string text;
      switch (s.movement()) {
        case pb::SetWheels::ROTATE: text = "SetWheels, rotate\nspeed " + Number(s.speed_left()) + " (right = \u2212left)"; break;
        case pb::SetWheels::NO_ROTATION: text = "SetWheels, straight\nspeed " + Number(s.speed_left()); break;
        default: text = "SetWheels\nleft " + Number(s.speed_left()) + ", right " + Number(s.speed_right()); break;
      }
      if (s.flip_if_negative_target_angle()) text += "\nnegated when TargetAngle < 0";
      return text;
    }
    case pb::Node::kFuzzyLogic: return "FuzzyLogic" + FuzzySummary(type.fuzzy_logic());
    case pb::Node::kBranch: return "Branch\ntakes connection " + std::to_string(type.branch().take());
    case pb::Node::kNetwork: {
      std::string text = "network";
      if (node.nested() && !node.nested()->name().empty()) text += " \"" + node.nested()->name() + "\"";
      const std::string target = TargetName(type.network().target());
      if (!target.empty()) text += "\ntarget: " + target;
      return text;
    }
    case pb::Node::TYPE_NOT_SET: break;
  }
  return std::string(node.type_name());
}

}  // namespace

std::string ConnectionLabel(const pb::Node& type, int k, int count) {
  if (type.type_case() == pb::Node::kIfStatement) return k == 0 ? "true" : "false";
  if (type.type_case() == pb::Node::kBranch) return k == type.branch().take() ? "take" : std::to_string(k);
  return count > 1 ? std::to_string(k) : "";
}

NodeShade ShadeOf(const pb::Node& type) {
  switch (type.type_case()) {
    case pb::Node::kIfStatement:
    case pb::Node::kBranch: return NodeShade::kJudgement;
    case pb::Node::kSetWheels: return NodeShade::kWheels;
    case pb::Node::kFuzzyLogic: return NodeShade::kFuzzy;
    default: return NodeShade::kNetwork;
  }
}

pb::Node TypeOf(const Node& node) {
  pb::Node type;
  node.WriteType(type, /*inline_files=*/false);
  return type;
}

std::string NodeLabel(const Node& node, int index) {
  std::string label = (node.common.name.empty() ? "node " + std::to_string(index)
                                                : std::to_string(index) + ": " + node.common.name) +
                      "\n" + Contents(node, TypeOf(node));
  if (node.common.repeats > 1) label += "\nR = " + std::to_string(node.common.repeats);
  if (node.common.cost_given) label += "\ncost " + Number(node.common.cost / double(kTicksPerAllowance));
  return label;
}

}  // namespace cgnp::report
