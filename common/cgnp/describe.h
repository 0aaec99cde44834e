#ifndef CGNP_CGNP_DESCRIBE_H_
#define CGNP_CGNP_DESCRIBE_H_

#include <nlohmann/json.hpp>

#include "cgnp/network.h"

namespace cgnp {

// A JSON description of a network template:
//   nodes:  every node but the root, nested ones included, parents before their children:
//           {path, type, kind ("judgement"/"processing"), layer (1 = the top network's
//           nodes), repeats, connections, time_cost, reachable (from its network's start,
//           and its network reachable in turn), name when it has one}
//   node_count, genes: the optimised genes in genome order {name, alleles, size},
//   gene_count, solution_space (the exact count as a decimal string) and
//   solution_space_log10.
nlohmann::json DescribeNetwork(const Network& network);

}  // namespace cgnp

#endif  // CGNP_CGNP_DESCRIBE_H_
