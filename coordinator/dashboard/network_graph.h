#ifndef CGNP_COORDINATOR_DASHBOARD_NETWORK_GRAPH_H_
#define CGNP_COORDINATOR_DASHBOARD_NETWORK_GRAPH_H_

#include <nlohmann/json.hpp>

#include "cgnp/network.h"

namespace cgnp {

// A network as the run page draws it (app.js lays it out as SVG): one level of nodes, each
// nested network a level of its own inside its node, worded as the Graphviz pictures word
// them (report/node_label.h):
//   {name, start, node_count (every node, nested ones included: DescribeNetwork's),
//    nodes: [{index, path, type, kind ("judgement"/"processing"), shade ("judgement",
//             "wheels", "fuzzy", "network"), label, repeats, reachable,
//             values (what the run page's "Try a change" edits, as the node has them:
//             {variable, comparison, compare} of an IfStatement, {movement, speed_left,
//             speed_right} of a SetWheels, {take} of a Branch, {} otherwise),
//             connections: [{to, label}], network (a nested network's level, without
//             node_count; absent otherwise)}]}
// `path` is DescribeNetwork's ("nodes[2].network.nodes[0]"), the same as a replay's acting
// node (replay.h), so that the page can find the node that acted.
nlohmann::json NetworkGraph(const Network& network);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_NETWORK_GRAPH_H_
