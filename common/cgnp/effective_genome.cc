#include "cgnp/effective_genome.h"

#include <cassert>

namespace cgnp {
namespace {

// A gene's place in the genome, or (for a value the template fixes) the value itself.
struct IntGene {
  int gene = -1;     // index into the genome, -1 when fixed
  int fixed = 0;

  int In(const Genome& genome) const { return gene < 0 ? fixed : static_cast<int>(genome[gene]); }
};

// Counts the genes a visit offers.
class GeneCounter : public GeneVisitor {
 public:
  void Gene(const std::string&, const AlleleSet&, double&) override { ++count; }
  void Gene(const std::string&, const AlleleSet&, int&) override { ++count; }
  size_t count = 0;
};

}  // namespace

struct NodeLayout {
  size_t begin = 0, end = 0;      // the node's genes, nested ones included: [begin, end)
  std::vector<IntGene> connections;
  std::unique_ptr<EffectiveGenome::NetworkLayout> nested;   // when its nested network has genes
};

struct EffectiveGenome::NetworkLayout {
  IntGene start;
  std::vector<NodeLayout> nodes;
};

namespace {

// Walks `network` in VisitGenes's order, numbering genes from `next`.
std::unique_ptr<EffectiveGenome::NetworkLayout> LayOut(Network& network, size_t& next) {
  auto layout = std::make_unique<EffectiveGenome::NetworkLayout>();
  layout->start = network.optimize_start() ? IntGene{static_cast<int>(next++)} : IntGene{-1, network.start()};
  for (int i = 0; i < network.size(); ++i) {
    Node& node = network.node(i);
    NodeLayout n;
    n.begin = next;
    if (node.common.optimize_repeats) ++next;
    for (int c : node.common.connections)
      n.connections.push_back(node.common.optimize_connections ? IntGene{static_cast<int>(next++)} : IntGene{-1, c});
    GeneCounter data;
    node.VisitDataGenes(data, "");
    if (data.count > 0 && node.nested_genome()) {
      // A nested network's data genes are its own genome (SubNetwork::VisitDataGenes).
      const size_t before = next;
      n.nested = LayOut(const_cast<Network&>(*node.nested_genome()), next);
      assert(next - before == data.count);
      (void)before;
    } else {
      next += data.count;
    }
    n.end = next;
    layout->nodes.push_back(std::move(n));
  }
  return layout;
}

std::vector<bool> Reachable(const EffectiveGenome::NetworkLayout& layout, const Genome& genome) {
  const int size = static_cast<int>(layout.nodes.size());
  std::vector<bool> seen(size, false);
  std::vector<int> todo = {layout.start.In(genome)};
  while (!todo.empty()) {
    const int i = todo.back();
    todo.pop_back();
    if (i < 0 || i >= size || seen[i]) continue;
    seen[i] = true;
    for (const IntGene& c : layout.nodes[i].connections) todo.push_back(c.In(genome));
  }
  return seen;
}

void Canonicalise(const EffectiveGenome::NetworkLayout& layout, const Genome& first_values, Genome& genome) {
  const std::vector<bool> reachable = Reachable(layout, genome);
  for (size_t i = 0; i < layout.nodes.size(); ++i) {
    const NodeLayout& node = layout.nodes[i];
    if (!reachable[i]) {
      for (size_t g = node.begin; g < node.end; ++g) genome[g] = first_values[g];
    } else if (node.nested) {
      Canonicalise(*node.nested, first_values, genome);
    }
  }
}

}  // namespace

EffectiveGenome::EffectiveGenome(const Network& templ) {
  size_t next = 0;
  root_ = LayOut(const_cast<Network&>(templ), next);
  for (const GeneInfo& gene : ListGenes(templ)) first_values_.push_back(gene.alleles.value(0));
  assert(next == first_values_.size());
}

EffectiveGenome::~EffectiveGenome() = default;

Genome EffectiveGenome::Of(const Genome& genome) const {
  Genome out = genome;
  Canonicalise(*root_, first_values_, out);
  return out;
}

}  // namespace cgnp
