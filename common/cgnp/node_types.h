#ifndef CGNP_CGNP_NODE_TYPES_H_
#define CGNP_CGNP_NODE_TYPES_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cgnp/network_limits.h"
#include "cgnp/node.h"
#include "proto/network.pb.h"

namespace cgnp {

// Where a node is being built from, for messages and for file references.
struct BuildContext {
  std::string file;       // the file being loaded, named in every message
  std::string path;       // the node's path in it, "nodes[2]" or "nodes[0].network.inline.nodes[1]"
  std::string base_dir;   // SubNetwork file references are relative to this
  int depth = 0;          // nesting of file references, to catch cycles
  int nesting = 0;        // sub-networks around this one, inline or files (kMaxNetworkNesting)
  LoadBudget* budget = nullptr;   // nodes and bytes of the whole load; null: BuildNetwork makes one

  // "file: path: what": the message of an InputError about this node.
  std::string Where() const { return file + ": " + path; }
};

// A node type: how to build one from the file format, and its fixed facts. To add a type,
// add its message to the Node `type` oneof in network.proto, write the class, and add a row
// to the table in node_types.cc; the executor and the genome code need no change.
struct NodeType {
  pb::Node::TypeCase type_case;
  std::string name;          // as in files: "IfStatement"
  double default_cost;       // of the allowance 1.0, when the file gives none
  bool cost_fixed;           // the cost cannot be set (nested networks cost exactly 1)
  int min_connections;       // 1 for processing nodes
  int max_connections;
  // Builds the type-specific part; the common part is filled in by the caller afterwards.
  // Throws InputError (ctx.Where() + ": ...") for bad values.
  std::function<std::unique_ptr<Node>(const pb::Node&, const BuildContext&)> build;
};

// The type of `node` (by its `type` oneof), or null when none is set.
const NodeType* FindNodeType(pb::Node::TypeCase type_case);
const std::vector<NodeType>& NodeTypes();

}  // namespace cgnp

#endif  // CGNP_CGNP_NODE_TYPES_H_
