#include "cgnp/nodes/sub_network.h"

#include "cgnp/genome.h"
#include "cgnp/network_io.h"
#include "util/input_error.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

// File references deeper than this are taken for a cycle.
constexpr int kMaxFileDepth = 16;

Network BuildNested(const pb::SubNetwork& proto, const BuildContext& ctx) {
  if (ctx.nesting >= kMaxNetworkNesting)
    throw InputError(ctx.Where() + ".network: sub-networks nested more than " + std::to_string(kMaxNetworkNesting) +
                     " deep (inline and through files), more than a run definition can carry to workers");
  if (proto.has_inline_()) {
    BuildContext inner = ctx;
    inner.path = ctx.path + ".network.inline.";
    inner.nesting = ctx.nesting + 1;
    return *BuildNetwork(proto.inline_(), inner);
  }
  if (proto.file().empty())
    throw InputError(ctx.Where() + ".network: needs an inline network or a file");
  if (ctx.depth >= kMaxFileDepth)
    throw InputError(ctx.Where() + ".network.file: more than " + std::to_string(kMaxFileDepth) +
                     " nested file references (a cycle?)");
  const std::string path = JoinPath(ctx.base_dir, ExpandEnvironment(proto.file(), ctx.Where() + ".network.file"));
  BuildContext inner{path, "", DirectoryOf(path), ctx.depth + 1, ctx.nesting + 1, ctx.budget};
  pb::Network file_proto;
  try {
    file_proto = ReadNetworkFile(path, ctx.budget);
  } catch (const InputError& e) {
    throw InputError(ctx.Where() + ".network.file: " + e.what());
  }
  return *BuildNetwork(file_proto, inner);
}

}  // namespace

std::unique_ptr<Node> SubNetwork::Build(const pb::Node& node, const BuildContext& ctx) {
  const pb::SubNetwork& proto = node.network();
  if (!pb::Target_IsValid(proto.target()))
    throw InputError(ctx.Where() + ".network.target: unknown target");
  Network network = BuildNested(proto, ctx);
  pb::SubNetwork kept = proto;
  kept.clear_inline_();
  return std::unique_ptr<Node>(new SubNetwork(kept, std::move(network)));
}

SubNetwork::SubNetwork(const pb::SubNetwork& proto, Network network)
    : proto_(proto), network_(std::move(network)) {}

int SubNetwork::Execute(ExecutionContext& ctx) {
  ExecutionContext inner{ctx.env, Rebind(proto_.target(), ctx.target),
                         ctx.trace, ctx.layer + 1};
  network_.Execute(inner);
  return 0;
}

void SubNetwork::VisitDataGenes(GeneVisitor& visitor, const std::string& prefix) {
  if (proto_.optimize()) VisitGenes(network_, visitor, prefix + "network.");
}

void SubNetwork::WriteType(pb::Node& out, bool inline_files) const {
  pb::SubNetwork* proto = out.mutable_network();
  *proto = proto_;
  if (inline_files || proto_.file().empty()) {
    proto->clear_file();
    *proto->mutable_inline_() = NetworkToProto(network_, inline_files);
  }
}

}  // namespace cgnp
