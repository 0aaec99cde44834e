#include "report/network_dot.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "proto/network.pb.h"
#include "report/node_label.h"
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

const char* Fill(NodeShade shade) {
  switch (shade) {
    case NodeShade::kJudgement: return kJudgementFill;
    case NodeShade::kWheels: return kWheelsFill;
    case NodeShade::kFuzzy: return kFuzzyFill;
    case NodeShade::kNetwork: break;
  }
  return kNetworkFill;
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
      const pb::Node type = TypeOf(node);
      const std::string label = NodeLabel(node, i);
      const char* fill = Fill(ShadeOf(type));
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
        const std::string label_k = ConnectionLabel(type, static_cast<int>(k), static_cast<int>(connections.size()));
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
