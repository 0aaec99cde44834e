#include "cgnp/nodes/sub_network.h"

#include <glob.h>

#include <algorithm>

#include <google/protobuf/util/message_differencer.h>

#include "cgnp/genome.h"
#include "cgnp/network_io.h"
#include "util/input_error.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

// File references deeper than this are taken for a cycle.
constexpr int kMaxFileDepth = 16;

void CheckNesting(const BuildContext& ctx) {
  if (ctx.nesting >= kMaxNetworkNesting)
    throw InputError(ctx.Where() + ".network: sub-networks nested more than " + std::to_string(kMaxNetworkNesting) +
                     " deep (inline and through files), more than a run definition can carry to workers");
}

Network BuildInline(const pb::Network& proto, const BuildContext& ctx, const std::string& field) {
  CheckNesting(ctx);
  BuildContext inner = ctx;
  inner.path = ctx.path + field + ".";
  inner.nesting = ctx.nesting + 1;
  return *BuildNetwork(proto, inner);
}

// `path` already expanded and resolved; `field` names the reference in messages.
Network BuildFromFile(const std::string& path, const BuildContext& ctx, const std::string& field) {
  CheckNesting(ctx);
  if (ctx.depth >= kMaxFileDepth)
    throw InputError(ctx.Where() + field + ": more than " + std::to_string(kMaxFileDepth) +
                     " nested file references (a cycle?)");
  BuildContext inner{path, "", DirectoryOf(path), ctx.depth + 1, ctx.nesting + 1, ctx.budget};
  pb::Network file_proto;
  try {
    file_proto = ReadNetworkFile(path, ctx.budget);
  } catch (const InputError& e) {
    throw InputError(ctx.Where() + field + ": " + e.what());
  }
  return *BuildNetwork(file_proto, inner);
}

std::string ResolvedPath(const std::string& file, const BuildContext& ctx, const std::string& field) {
  return JoinPath(ctx.base_dir, ExpandEnvironment(file, ctx.Where() + field));
}

Network BuildSource(const pb::SubNetwork& proto, const BuildContext& ctx) {
  if (proto.has_inline_()) return BuildInline(proto.inline_(), ctx, ".network.inline");
  if (proto.file().empty()) throw InputError(ctx.Where() + ".network: needs an inline network or a file");
  return BuildFromFile(ResolvedPath(proto.file(), ctx, ".network.file"), ctx, ".network.file");
}

// The files matching `pattern`, sorted by path so that every machine numbers them alike.
std::vector<std::string> Matches(const std::string& pattern, const std::string& where) {
  glob_t found{};
  const int status = ::glob(pattern.c_str(), GLOB_NOSORT, nullptr, &found);
  std::vector<std::string> paths;
  if (status == 0) paths.assign(found.gl_pathv, found.gl_pathv + found.gl_pathc);
  ::globfree(&found);
  if (status != 0 && status != GLOB_NOMATCH) throw InputError(where + ": cannot list '" + pattern + "'");
  std::sort(paths.begin(), paths.end());
  return paths;
}

bool SameNetwork(const Network& a, const Network& b) {
  return google::protobuf::util::MessageDifferencer::Equals(NetworkToProto(a, true), NetworkToProto(b, true));
}

void AddDistinct(std::vector<Network>& networks, Network candidate) {
  for (const Network& n : networks)
    if (SameNetwork(n, candidate)) return;
  networks.push_back(std::move(candidate));
}

// The source first, then every distinct alternative, inline or matched, in order.
std::vector<Network> BuildNetworks(const pb::SubNetwork& proto, const BuildContext& ctx) {
  std::vector<Network> networks;
  networks.push_back(BuildSource(proto, ctx));
  for (int i = 0; i < proto.alternatives_size(); ++i)
    AddDistinct(networks, BuildInline(proto.alternatives(i), ctx, ".network.alternatives[" + std::to_string(i) + "]"));
  for (int i = 0; i < proto.alternative_files_size(); ++i) {
    const std::string field = ".network.alternative_files[" + std::to_string(i) + "]";
    for (const std::string& path : Matches(ResolvedPath(proto.alternative_files(i), ctx, field), ctx.Where() + field))
      AddDistinct(networks, BuildFromFile(path, ctx, field));
  }
  return networks;
}

}  // namespace

std::unique_ptr<Node> SubNetwork::Build(const pb::Node& node, const BuildContext& ctx) {
  const pb::SubNetwork& proto = node.network();
  if (!pb::Target_IsValid(proto.target()))
    throw InputError(ctx.Where() + ".network.target: unknown target");
  // Inline alternatives are what writing out in full leaves of the patterns; both at once
  // could not be written back with references kept without renumbering the choice.
  if (proto.alternatives_size() > 0 && proto.alternative_files_size() > 0)
    throw InputError(ctx.Where() + ".network: give alternatives or alternative_files, not both");
  const bool has_alternatives = proto.alternatives_size() > 0 || proto.alternative_files_size() > 0;
  if (proto.optimize() && has_alternatives)
    throw InputError(ctx.Where() + ".network: alternatives are for pre-trained networks; they cannot be optimized");
  std::vector<Network> networks = BuildNetworks(proto, ctx);
  if (proto.choice() < 0 || proto.choice() >= static_cast<int>(networks.size()))
    throw InputError(ctx.Where() + ".network.choice: " + std::to_string(proto.choice()) + " is not in 0.." +
                     std::to_string(networks.size() - 1) + " (the source and its distinct alternatives)");
  pb::SubNetwork kept = proto;
  kept.clear_inline_();
  kept.clear_alternatives();
  kept.clear_choice();
  return std::unique_ptr<Node>(new SubNetwork(kept, std::move(networks), proto.choice()));
}

SubNetwork::SubNetwork(const pb::SubNetwork& proto, std::vector<Network> networks, int choice)
    : proto_(proto), networks_(std::move(networks)), choice_(choice) {}

int SubNetwork::Execute(ExecutionContext& ctx) {
  ExecutionContext inner{ctx.env, Rebind(proto_.target(), ctx.target),
                         ctx.trace, ctx.layer + 1};
  chosen().Execute(inner);
  return 0;
}

void SubNetwork::VisitDataGenes(GeneVisitor& visitor, const std::string& prefix) {
  if (proto_.optimize()) VisitGenes(networks_[0], visitor, prefix + "network.");
  if (networks_.size() > 1)
    visitor.Gene(prefix + "network.choice", AlleleSet::Integers(0, static_cast<int>(networks_.size()) - 1), choice_);
}

void SubNetwork::WriteType(pb::Node& out, bool inline_files) const {
  pb::SubNetwork* proto = out.mutable_network();
  *proto = proto_;
  if (inline_files || proto_.file().empty()) {
    proto->clear_file();
    *proto->mutable_inline_() = NetworkToProto(networks_[0], inline_files);
  }
  if (inline_files || proto_.alternative_files().empty()) {
    // Written out, so that a choice means the same network wherever the file is read.
    proto->clear_alternative_files();
    for (size_t i = 1; i < networks_.size(); ++i) *proto->add_alternatives() = NetworkToProto(networks_[i], inline_files);
  }
  proto->set_choice(choice_);
}

}  // namespace cgnp
