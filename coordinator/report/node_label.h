#ifndef CGNP_COORDINATOR_REPORT_NODE_LABEL_H_
#define CGNP_COORDINATOR_REPORT_NODE_LABEL_H_

#include <string>

#include "cgnp/node.h"
#include "proto/network.pb.h"

namespace cgnp::report {

// How a drawing of a network describes a node and its connections: the one wording that
// the Graphviz pictures (network_dot.h) and the dashboard's graph (dashboard/network_json.h)
// share. Lines are separated by '\n'.

// What a node draws as: judgements (IfStatement, Branch), wheels, fuzzy engines, nested
// networks.
enum class NodeShade { kJudgement, kWheels, kFuzzy, kNetwork };
NodeShade ShadeOf(const pb::Node& type);

// The node's type written out (Node::WriteType, files not inlined).
pb::Node TypeOf(const Node& node);

// "node 3" or "3: name", then the type and the values inside it ("IfStatement\n
// AbsTargetAngle > 81", wheel speeds and movement, the fuzzy engine's name and variables, a
// nested network's name and target), then "R = n" when above 1 and "cost c" when given.
std::string NodeLabel(const Node& node, int index);

// The label of connection `k` of `count`: "true"/"false" from an IfStatement, "take" or the
// index from a Branch, the index when a node has several, else "".
std::string ConnectionLabel(const pb::Node& type, int k, int count);

}  // namespace cgnp::report

#endif  // CGNP_COORDINATOR_REPORT_NODE_LABEL_H_
