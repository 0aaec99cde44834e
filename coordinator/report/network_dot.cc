#include "report/network_dot.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "proto/network.pb.h"
#include "util/child_process.h"
#include "util/text_file.h"

namespace cgnp::report {
namespace {

// Colours: judgements yellow, wheels blue, fuzzy engines green, nested networks lavender;
// what the start node never reaches grey.
constexpr const char* kJudgementFill = "#fff4c2";
constexpr const char* kWheelsFill = "#d6e6ff";
constexpr const char* kFuzzyFill = "#d9f2d9";
constexpr const char* kNetworkFill = "#e8e0f5";
constexpr const char* kClusterFill = "#f8f7fc";
constexpr const char* kUnreachedFill = "#f0f0f0";
constexpr const char* kUnreachedLine = "#9a9a9a";
constexpr const char* kUnreachedText = "#808080";

// A DOT string literal's content: quotes and backslashes escaped, newlines as \n.
std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') out += "\\n";
    else out += c;
  }
  return out + "\"";
}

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

std::string EdgeLabel(const pb::Node& type, int k, int count) {
  if (type.type_case() == pb::Node::kIfStatement) return k == 0 ? "true" : "false";
  if (type.type_case() == pb::Node::kBranch) return k == type.branch().take() ? "take" : std::to_string(k);
  return count > 1 ? std::to_string(k) : "";
}

class DotWriter {
 public:
  std::string nodes;
  std::string edges;

  // Writes the nodes of `network` (ids `prefix` + index) at `indent`, and collects its edges.
  void Network(const cgnp::Network& network, const std::string& prefix, bool reached, const std::string& indent) {
    const std::vector<bool> reachable = network.Reachable();
    for (int i = 0; i < network.size(); ++i) {
      const Node& node = network.node(i);
      const std::string id = prefix + std::to_string(i);
      const bool on = reached && reachable[i];
      pb::Node type;
      node.WriteType(type, /*inline_files=*/false);
      std::string label = (node.common.name.empty() ? "node " + std::to_string(i) : std::to_string(i) + ": " + node.common.name) + "\n" +
                          Contents(node, type);
      if (node.common.repeats > 1) label += "\nR = " + std::to_string(node.common.repeats);
      if (node.common.cost_given) label += "\ncost " + Number(node.common.cost / double(kTicksPerAllowance));
      const char* fill = type.type_case() == pb::Node::kIfStatement || type.type_case() == pb::Node::kBranch
                             ? kJudgementFill
                         : type.type_case() == pb::Node::kSetWheels  ? kWheelsFill
                         : type.type_case() == pb::Node::kFuzzyLogic ? kFuzzyFill
                                                                     : kNetworkFill;
      std::string attributes = "label=" + Quoted(label) + ", fillcolor=\"" + (on ? fill : kUnreachedFill) + "\"";
      if (!on)
        attributes += std::string(", style=\"rounded,filled,dashed\", color=\"") + kUnreachedLine +
                      "\", fontcolor=\"" + kUnreachedText + "\"";
      if (const cgnp::Network* nested = node.nested()) {
        const std::string cluster = "cluster_" + id;
        nodes += indent + "subgraph " + cluster + " {\n";
        const std::string inner = indent + "  ";
        nodes += inner + "label=" + Quoted(nested->name().empty() ? "nested network" : nested->name()) + ";\n";
        nodes += inner + "fontsize=12; labeljust=l;\n";
        if (on) nodes += inner + "style=\"rounded,filled\"; fillcolor=\"" + kClusterFill + "\"; color=\"#7a6aa8\";\n";
        else nodes += inner + "style=\"rounded,dashed\"; color=\"" + kUnreachedLine + "\"; fontcolor=\"" + kUnreachedText + "\";\n";
        nodes += inner + id + " [" + attributes + (on ? ", style=\"filled,bold\"" : "") + "];\n";
        Network(*nested, id + "_", on, inner);
        edges += "  " + id + " -> " + id + "_" + std::to_string(nested->start()) +
                 " [label=\"start\", style=dotted, arrowhead=empty" + Unreached(on) + "];\n";
        nodes += indent + "}\n";
      } else {
        nodes += indent + id + " [" + attributes + "];\n";
      }
      const auto& connections = node.common.connections;
      for (size_t k = 0; k < connections.size(); ++k) {
        const std::string label_k = EdgeLabel(type, static_cast<int>(k), static_cast<int>(connections.size()));
        edges += "  " + id + " -> " + prefix + std::to_string(connections[k]) + " [" +
                 (label_k.empty() ? "" : "label=" + Quoted(label_k) + ", ") + "class=\"connection\"" + Unreached(on) +
                 "];\n";
      }
    }
  }

 private:
  static std::string Unreached(bool on) {
    return on ? "" : std::string(", style=dashed, color=\"") + kUnreachedLine + "\", fontcolor=\"" + kUnreachedText + "\"";
  }
};

bool Executable(const std::string& path) { return ::access(path.c_str(), X_OK) == 0; }

std::string FindOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + program;
    if (Executable(candidate) && std::filesystem::is_regular_file(candidate)) return candidate;
  }
  return "";
}

std::string ReadIfThere(const std::string& path) {
  try {
    return ReadFile(path);
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace

std::string NetworkToDot(const Network& network, const std::string& title) {
  DotWriter writer;
  writer.Network(network, "n", true, "  ");
  std::string dot = "digraph " + Quoted(network.name().empty() ? "network" : network.name()) + " {\n";
  dot += "  graph [label=" + Quoted(title) +
         ", labelloc=t, fontsize=15, fontname=\"DejaVu Sans\", rankdir=TB, nodesep=0.35, ranksep=0.45];\n";
  dot += "  node [shape=box, style=\"rounded,filled\", fontname=\"DejaVu Sans\", fontsize=11, color=\"#333333\", "
         "margin=\"0.14,0.07\"];\n";
  dot += "  edge [fontname=\"DejaVu Sans\", fontsize=10, color=\"#333333\"];\n";
  dot += "  start [shape=point, width=0.14, label=\"\"];\n";
  dot += writer.nodes;
  dot += "  start -> n" + std::to_string(network.start()) + " [label=\"start\", style=bold];\n";
  dot += writer.edges;
  dot += "}\n";
  return dot;
}

bool DotAvailable() { return !FindOnPath("dot").empty(); }

std::string RenderDotSvg(const std::string& dot_path, const std::string& svg_path) {
  const std::string dot = FindOnPath("dot");
  if (dot.empty()) return "Graphviz's dot is not on PATH: no network.svg (render network.dot with `dot -Tsvg`)";
  const std::string out_tmp = svg_path + ".dot-out." + std::to_string(::getpid());
  const std::string err_tmp = svg_path + ".dot-err." + std::to_string(::getpid());
  std::string note;
  try {
    ChildProcess child({dot, "-Tsvg", dot_path}, ChildOptions{.stdout_path = out_tmp, .stderr_path = err_tmp});
    const int status = child.Wait();
    const std::string svg = ReadIfThere(out_tmp);
    if (status == 0 && !svg.empty()) {
      WriteFileAtomically(svg_path, svg);
    } else {
      std::string message = ReadIfThere(err_tmp);
      while (!message.empty() && (message.back() == '\n' || message.back() == '\r')) message.pop_back();
      note = "dot -Tsvg failed (status " + std::to_string(status) + "): " + message;
    }
  } catch (const std::system_error& e) {
    note = std::string("could not run dot: ") + e.what();
  }
  std::error_code ignored;
  std::filesystem::remove(out_tmp, ignored);
  std::filesystem::remove(err_tmp, ignored);
  return note;
}

}  // namespace cgnp::report
