#ifndef CGNP_CGNP_GENOME_H_
#define CGNP_CGNP_GENOME_H_

#include <memory>
#include <string>
#include <vector>

#include "cgnp/allele_set.h"
#include "cgnp/network.h"
#include "util/big_uint.h"

namespace cgnp {

// A genome is the optimised genes of a network template in the order of the thesis's
// Figures 6.6 and 6.8: the start node ID, then for each node its repeats R, its connections
// C1..Cn and its data ND1..NDr, each only when the template marks it optimised. A nested
// network marked `optimize` contributes its own genome, in the same order, as its node's data.
using Genome = std::vector<double>;

struct GeneInfo {
  std::string name;     // "start", "nodes[1].repeats", "nodes[0].network.nodes[2].compare"
  AlleleSet alleles;
};

// Offers every optimised gene of `network` to `visitor`, names starting with `prefix`.
void VisitGenes(Network& network, GeneVisitor& visitor, const std::string& prefix = "");

// The template's genes, in genome order.
std::vector<GeneInfo> ListGenes(const Network& network);

// The genome holding `network`'s current values.
Genome Encode(const Network& network);

// A copy of `templ` with the genome's values, reset to its start node. Throws InputError
// when the genome has the wrong length or a value outside its gene's allele set (the message
// names the gene).
std::unique_ptr<Network> Decode(const Network& templ, const Genome& genome);

// The number of distinct genomes: the product of the allele-set sizes (exact), and its log10.
BigUint SolutionSpace(const std::vector<GeneInfo>& genes);
double SolutionSpaceLog10(const std::vector<GeneInfo>& genes);

}  // namespace cgnp

#endif  // CGNP_CGNP_GENOME_H_
