#ifndef CGNP_CGNP_EFFECTIVE_GENOME_H_
#define CGNP_CGNP_EFFECTIVE_GENOME_H_

#include <memory>
#include <vector>

#include "cgnp/genome.h"
#include "cgnp/network.h"

namespace cgnp {

// The part of a genome that can matter. A node that no path from its network's start node
// reaches (over every connection, as Network::Reachable) never becomes current, so it never
// executes, costs no time and is never reset: two genomes that differ only in the genes of
// such nodes (their repeats, connections and data, a nested network's genes included)
// behave identically in every scenario, step for step. Of() maps every genome to one
// representative of its class, so that a result cache keyed by it evaluates each behaviour
// once (hill-climbing neighbours that change only unreachable nodes cost nothing).
class EffectiveGenome {
 public:
  // The layout of `templ`'s genes (genome.h's order). Throws nothing.
  explicit EffectiveGenome(const Network& templ);
  ~EffectiveGenome();

  // `genome` with every gene of an unreachable node set to the first value of its allele
  // set (always a valid value, whatever the template holds). Genes of reachable nodes, and
  // the start genes, keep their values; reachability is judged on `genome`'s own start and
  // connections, recursively inside nested networks. Of(Of(g)) == Of(g). `genome` must have
  // the template's length (Decode's check).
  Genome Of(const Genome& genome) const;

  struct NetworkLayout;

 private:
  std::unique_ptr<NetworkLayout> root_;
  Genome first_values_;   // per gene, the first value of its allele set
};

}  // namespace cgnp

#endif  // CGNP_CGNP_EFFECTIVE_GENOME_H_
