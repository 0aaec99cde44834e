#ifndef CGNP_CGNP_NODE_H_
#define CGNP_CGNP_NODE_H_

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cgnp/allele_set.h"
#include "cgnp/environment.h"
#include "cgnp/time_cost.h"
#include "cgnp/trace.h"
#include "proto/network.pb.h"

namespace cgnp {

class Network;

// What a node sees while it executes.
struct ExecutionContext {
  Environment& env;
  pb::Target target;        // what target-relative variables refer to; never TARGET_INHERIT
  TraceSink* trace;         // may be null
  int layer;                // 1 at the top network

  double Read(VariableId id) const { return env.Read(id, target); }
};

// The target a node bound to `own` reads under a parent reading `inherited`.
inline pb::Target Rebind(pb::Target own, pb::Target inherited) {
  return own == pb::TARGET_INHERIT ? inherited : own;
}

// Receives a node's optimised genes in genome order: each with its name (a path such as
// "nodes[2].compare"), its allele set, and the field that holds its value, so that one walk
// serves listing, encoding and decoding (common/cgnp/genome.h).
class GeneVisitor {
 public:
  virtual ~GeneVisitor() = default;
  virtual void Gene(const std::string& name, const AlleleSet& alleles, double& value) = 0;
  virtual void Gene(const std::string& name, const AlleleSet& alleles, int& value) = 0;
};

// The structure every node has, whatever its type (thesis Figure 6.6: R, C1..Cn).
struct NodeCommon {
  std::string name;
  int repeats = 1;                  // Repeated Executions R
  std::vector<int> connections;     // indices of nodes in the same network
  bool optimize_connections = false;
  bool optimize_repeats = false;
  int max_repeats = 10;             // range of the repeats gene: 1..max_repeats
  Ticks cost = 0;                   // time cost, in (0, kTicksPerAllowance]
  bool cost_given = false;          // set in the file, rather than the type's default
  pb::Layout layout;
};

// A CGNP node. A judgement node has two or more connections and returns the one to follow;
// a processing node has one and acts on the environment, which ends the execution. New node
// types derive from this and register in node_types.cc; the executor (network.cc) and the
// genome code (genome.cc) only use this interface.
class Node {
 public:
  virtual ~Node() = default;

  // The name of the type in files and descriptions ("IfStatement").
  virtual std::string_view type_name() const = 0;

  // Executes the node once: processing nodes act and return 0; judgement nodes return the
  // index of the connection to follow.
  virtual int Execute(ExecutionContext& ctx) = 0;

  // Called whenever the node becomes the current node of its network: clears any state kept
  // between repeated executions (a nested network goes back to its start node).
  virtual void Reset() {}

  // Offers the node's optimised data genes (ND1..NDr), named `prefix` + field.
  virtual void VisitDataGenes(GeneVisitor& /*visitor*/, const std::string& /*prefix*/) {}

  // Writes the type-specific part (the `type` oneof) of the file format.
  virtual void WriteType(pb::Node& out, bool inline_files) const = 0;

  virtual std::unique_ptr<Node> Clone() const = 0;

  // The nested network of a SubNetwork node (the one that runs), else null.
  virtual const Network* nested() const { return nullptr; }

  // The nested network whose genome is this node's data genes (a SubNetwork marked
  // `optimize`), else null.
  virtual const Network* nested_genome() const { return nullptr; }

  bool is_judgement() const { return common.connections.size() >= 2; }

  NodeCommon common;
};

}  // namespace cgnp

#endif  // CGNP_CGNP_NODE_H_
