#include "cgnp/describe.h"

#include "cgnp/genome.h"

namespace cgnp {
namespace {

void DescribeNodes(const Network& network, const std::string& prefix, int layer,
                   bool network_reachable, nlohmann::json& out) {
  const std::vector<bool> reachable = network.Reachable();
  for (int i = 0; i < network.size(); ++i) {
    const Node& node = network.node(i);
    const std::string path = prefix + "nodes[" + std::to_string(i) + "]";
    nlohmann::json entry = {
        {"path", path},
        {"type", node.type_name()},
        {"kind", node.is_judgement() ? "judgement" : "processing"},
        {"layer", layer},
        {"repeats", node.common.repeats},
        {"connections", node.common.connections},
        {"time_cost", TicksToAllowance(node.common.cost)},
        {"reachable", network_reachable && reachable[i]},
    };
    if (!node.common.name.empty()) entry["name"] = node.common.name;
    out.push_back(std::move(entry));
    if (const Network* nested = node.nested())
      DescribeNodes(*nested, path + ".network.", layer + 1, network_reachable && reachable[i], out);
  }
}

}  // namespace

nlohmann::json DescribeNetwork(const Network& network) {
  nlohmann::json nodes = nlohmann::json::array();
  DescribeNodes(network, "", 1, true, nodes);
  const std::vector<GeneInfo> genes = ListGenes(network);
  nlohmann::json gene_list = nlohmann::json::array();
  for (const GeneInfo& gene : genes)
    gene_list.push_back({{"name", gene.name}, {"alleles", gene.alleles.ToString()},
                         {"size", gene.alleles.size()}});
  nlohmann::json out;
  out["name"] = network.name();
  out["node_count"] = nodes.size();
  out["nodes"] = std::move(nodes);
  out["gene_count"] = genes.size();
  out["genes"] = std::move(gene_list);
  out["solution_space"] = SolutionSpace(genes).ToDecimal();
  out["solution_space_log10"] = SolutionSpaceLog10(genes);
  return out;
}

}  // namespace cgnp
