#ifndef CGNP_COORDINATOR_DASHBOARD_NETWORK_EDITS_H_
#define CGNP_COORDINATOR_DASHBOARD_NETWORK_EDITS_H_

#include <cstddef>

#include <nlohmann/json.hpp>

#include "proto/network.pb.h"

namespace cgnp {

// A change tried on the run page ("Try a change"): edits of a network's nodes, as JSON, applied
// to its file form. `edits` is an array of at most kMaxNetworkEdits objects, each naming a
// node by NetworkGraph's path ("nodes[2]", "nodes[2].network.nodes[0]") and one or more of
// the fields the page edits:
//   {"node": PATH,
//    "compare": a finite number            (IfStatement),
//    "comparison": "LESS" or "GREATER"     (IfStatement),
//    "speed_left": a number in [-1, 1]     (SetWheels),
//    "speed_right": a number in [-1, 1]    (SetWheels with movement NORMAL: the others ignore it),
//    "take": a whole number                (Branch),
//    "repeats": a whole number >= 1,
//    "connections": [whole numbers]        (as many as the node has)}
// Later edits of the same field win. Values are checked for their form here; whether the
// edited network is one (connections within its level, repeats within max_repeats, ...) is
// BuildNetwork's to say. Throws InputError with one message naming the place, e.g.
// "edits[1].speed_left: must be a number in [-1, 1]" or "edits[0].node: nodes[9]: the
// network has 8 nodes (0..7)". `network` must be self-contained (nested networks inline,
// NetworkToProto with inline_files), as a run's network files are.
inline constexpr std::size_t kMaxNetworkEdits = 256;

pb::Network EditNetwork(pb::Network network, const nlohmann::json& edits);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_NETWORK_EDITS_H_
