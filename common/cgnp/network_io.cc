#include "cgnp/network_io.h"

#include <cmath>

#include "cgnp/thesis_xml.h"
#include "util/input_error.h"
#include "util/message_checks.h"
#include "util/text_file.h"
#include "util/text_proto.h"

namespace cgnp {
namespace {

Ticks CostTicks(const pb::Node& proto, const NodeType& type, const BuildContext& ctx) {
  const double cost = proto.time_cost() == 0 ? type.default_cost : proto.time_cost();
  const std::string where = ctx.Where() + ".time_cost";
  if (type.cost_fixed && proto.time_cost() != 0 && proto.time_cost() != type.default_cost)
    throw InputError(where + ": a " + type.name + " node always costs " + std::to_string(type.default_cost));
  if (!std::isfinite(cost) || cost <= 0 || cost > 1)
    throw InputError(where + ": must be in (0, 1], the share of one execution's allowance");
  const double ticks = cost * kTicksPerAllowance;
  if (std::fabs(ticks - std::round(ticks)) > 1e-3)
    throw InputError(where + ": must be a multiple of 0.000001");
  return static_cast<Ticks>(std::llround(ticks));
}

NodeCommon BuildCommon(const pb::Node& proto, const NodeType& type, int network_size,
                       const BuildContext& ctx) {
  NodeCommon common;
  common.name = proto.name();
  if (proto.repeats() < 0) throw InputError(ctx.Where() + ".repeats: must be at least 1");
  common.repeats = proto.repeats() == 0 ? 1 : proto.repeats();
  if (proto.max_repeats() < 0) throw InputError(ctx.Where() + ".max_repeats: must be at least 1");
  if (proto.max_repeats() > 0) common.max_repeats = proto.max_repeats();
  if (proto.optimize_repeats() && common.repeats > common.max_repeats)
    throw InputError(ctx.Where() + ".repeats: " + std::to_string(common.repeats) +
                     " is above max_repeats " + std::to_string(common.max_repeats));
  const int n = proto.connections_size();
  if (n < type.min_connections || n > type.max_connections)
    throw InputError(ctx.Where() + ".connections: a " + type.name + " node needs " +
                     (type.min_connections == type.max_connections
                          ? std::to_string(type.min_connections)
                          : "at least " + std::to_string(type.min_connections)) +
                     ", not " + std::to_string(n));
  for (int c = 0; c < n; ++c) {
    const int target = proto.connections(c);
    if (target < 0 || target >= network_size)
      throw InputError(ctx.Where() + ".connections[" + std::to_string(c) + "]: " +
                       std::to_string(target) + " is not a node of this network (0.." +
                       std::to_string(network_size - 1) + ")");
    common.connections.push_back(target);
  }
  common.optimize_connections = proto.optimize_connections();
  common.optimize_repeats = proto.optimize_repeats();
  common.cost = CostTicks(proto, type, ctx);
  common.cost_given = proto.time_cost() != 0;
  if (!std::isfinite(proto.layout().x()) || !std::isfinite(proto.layout().y()))
    throw InputError(ctx.Where() + ".layout: not a finite position");
  common.layout = proto.layout();
  return common;
}

std::unique_ptr<Node> BuildNode(const pb::Node& proto, int network_size, const BuildContext& ctx) {
  const NodeType* type = FindNodeType(proto.type_case());
  if (!type) throw InputError(ctx.Where() + ": the node has no type (if_statement, set_wheels, ...)");
  std::unique_ptr<Node> node = type->build(proto, ctx);
  node->common = BuildCommon(proto, *type, network_size, ctx);
  return node;
}

}  // namespace

pb::Network ParseNetworkText(const std::string& text, const std::string& file) {
  pb::Network proto;
  ParseTextProto(text, file, &proto);
  return proto;
}

pb::Network ReadNetworkFile(const std::string& path, LoadBudget* budget) {
  const std::string text = ReadFile(path);
  if (budget) budget->AddBytes(text.size(), path);
  if (!LooksLikeThesisXml(text)) return ParseNetworkText(text, path);
  pb::Network imported = ImportThesisXml(text, path);
  CheckMessageValues(imported, path);
  return imported;
}

std::unique_ptr<Network> BuildNetwork(const pb::Network& proto, const BuildContext& given) {
  LoadBudget own_budget;
  BuildContext ctx = given;
  if (!ctx.budget) {
    ctx.budget = &own_budget;
    // A network that did not come through a file parse (a run definition) gets the same value
    // checks here; for a file they ran when it was parsed.
    if (ctx.nesting == 0) CheckMessageValues(proto, ctx.file);
  }
  const std::string where = ctx.file + ": " + (ctx.path.empty() ? "" : ctx.path);
  const int n = proto.nodes_size();
  if (n == 0) throw InputError(where + "nodes: a network needs at least one node");
  ctx.budget->AddNodes(n, where + "nodes");
  if (proto.start() < 0 || proto.start() >= n)
    throw InputError(where + "start: " + std::to_string(proto.start()) +
                     " is not a node of this network (0.." + std::to_string(n - 1) + ")");
  std::vector<std::unique_ptr<Node>> nodes;
  for (int i = 0; i < n; ++i) {
    BuildContext node_ctx = ctx;
    node_ctx.path = ctx.path + "nodes[" + std::to_string(i) + "]";
    nodes.push_back(BuildNode(proto.nodes(i), n, node_ctx));
  }
  return std::make_unique<Network>(proto.name(), proto.start(), proto.optimize_start(), std::move(nodes));
}

std::unique_ptr<Network> LoadNetwork(const std::string& path) {
  LoadBudget budget;
  BuildContext ctx{path, "", DirectoryOf(path), 0};
  ctx.budget = &budget;
  return BuildNetwork(ReadNetworkFile(path, &budget), ctx);
}

pb::Network NetworkToProto(const Network& network, bool inline_files) {
  pb::Network proto;
  proto.set_name(network.name());
  proto.set_start(network.start());
  proto.set_optimize_start(network.optimize_start());
  for (int i = 0; i < network.size(); ++i) {
    const Node& node = network.node(i);
    const NodeCommon& common = node.common;
    pb::Node* out = proto.add_nodes();
    out->set_name(common.name);
    if (common.repeats != 1) out->set_repeats(common.repeats);
    for (int c : common.connections) out->add_connections(c);
    out->set_optimize_connections(common.optimize_connections);
    out->set_optimize_repeats(common.optimize_repeats);
    if (common.max_repeats != NodeCommon{}.max_repeats) out->set_max_repeats(common.max_repeats);
    if (common.cost_given) out->set_time_cost(TicksToAllowance(common.cost));
    if (common.layout.x() != 0 || common.layout.y() != 0) *out->mutable_layout() = common.layout;
    node.WriteType(*out, inline_files);
  }
  return proto;
}

std::string NetworkToText(const pb::Network& proto) {
  return ToTextProto(proto);
}

}  // namespace cgnp
