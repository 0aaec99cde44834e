#include "cgnp/nodes/branch.h"

#include "util/input_error.h"

namespace cgnp {

std::unique_ptr<Node> Branch::Build(const pb::Node& node, const BuildContext& ctx) {
  const int take = node.branch().take();
  if (take < 0 || take >= node.connections_size())
    throw InputError(ctx.Where() + ".branch.take: " + std::to_string(take) +
                     " is not one of the node's " + std::to_string(node.connections_size()) +
                     " connections");
  return std::unique_ptr<Node>(new Branch(take));
}

}  // namespace cgnp
