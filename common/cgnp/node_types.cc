#include "cgnp/node_types.h"

#include <climits>

#include "cgnp/nodes/branch.h"
#include "cgnp/nodes/fuzzy_logic.h"
#include "cgnp/nodes/if_statement.h"
#include "cgnp/nodes/set_wheels.h"
#include "cgnp/nodes/sub_network.h"

namespace cgnp {

// Default costs: a judgement costs 0.1 (the thesis's example of an IF statement, so up to
// ten per execution); processing nodes 0.1 too, so that a short chain of judgements and its
// action fit into one execution; a nested network exactly 1.0 (Section 6.2.1).
const std::vector<NodeType>& NodeTypes() {
  static const std::vector<NodeType> types = {
      {pb::Node::kIfStatement, "IfStatement", 0.1, false, 2, 2, &IfStatement::Build},
      {pb::Node::kSetWheels, "SetWheels", 0.1, false, 1, 1, &SetWheels::Build},
      {pb::Node::kFuzzyLogic, "FuzzyLogic", 0.1, false, 1, 1, &FuzzyLogic::Build},
      {pb::Node::kNetwork, "Network", 1.0, true, 1, 1, &SubNetwork::Build},
      {pb::Node::kBranch, "Branch", 0.1, false, 2, INT_MAX, &Branch::Build},
  };
  return types;
}

const NodeType* FindNodeType(pb::Node::TypeCase type_case) {
  for (const auto& type : NodeTypes())
    if (type.type_case == type_case) return &type;
  return nullptr;
}

}  // namespace cgnp
