#ifndef CGNP_COORDINATOR_REPORT_NETWORK_DOT_H_
#define CGNP_COORDINATOR_REPORT_NETWORK_DOT_H_

#include <string>

#include "cgnp/network.h"

namespace cgnp::report {

// A Graphviz DOT picture of `network` (after the thesis's Figures 7.5, 7.10, 7.14, 7.18):
//   - one node per CGNP node, labelled with its index, name, type and the values inside it
//     ("AbsTargetAngle > 81", wheel speeds and movement, the fuzzy engine's name and
//     variables, R when above 1); judgements yellow, wheels blue, fuzzy engines green;
//   - a nested network as a cluster (subgraph cluster_*) holding a header node (the
//     SubNetwork node itself: edges to and from it are its connections) and its own nodes,
//     with a dotted "start" edge from the header to its start node;
//   - every connection as one edge, labelled "true"/"false" from an IfStatement (and
//     "take"/the index from a Branch); the top network's start marked by a point node
//     "start" with an edge labelled "start";
//   - nodes the start node never reaches (Network::Reachable, and the nested networks of
//     nodes never reached) dashed and grey, with their edges.
std::string NetworkToDot(const Network& network, const std::string& title);

// Whether Graphviz's `dot` is on PATH.
bool DotAvailable();

// Runs `dot -Tsvg dot_path` and writes its output to svg_path through a temporary file and
// a rename. Returns "" on success, else a note saying why there is no picture (dot missing,
// or what dot printed when it failed).
std::string RenderDotSvg(const std::string& dot_path, const std::string& svg_path);

}  // namespace cgnp::report

#endif  // CGNP_COORDINATOR_REPORT_NETWORK_DOT_H_
