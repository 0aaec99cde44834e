#ifndef CGNP_CGNP_NETWORK_IO_H_
#define CGNP_CGNP_NETWORK_IO_H_

#include <memory>
#include <string>

#include "cgnp/network.h"
#include "cgnp/node_types.h"
#include "proto/network.pb.h"

namespace cgnp {

// Reading and writing networks. Files are protobuf text format (pb::Network), or thesis XML
// save files, told apart by their first character. Every malformed input throws InputError
// with one message naming the file and the place: "file:line:column: ..." for text that does
// not parse, "file: nodes[2].connections[0]: ..." for values that are wrong. Every network,
// loaded from files or received in a run definition, is held to the same limits
// (cgnp/network_limits.h: nesting, nodes and bytes in all) and the same value checks
// (util/message_checks.h: UTF-8 strings, finite numbers), so that a network the coordinator
// accepts is one every worker accepts.

// Parses a text-format network (not yet validated).
pb::Network ParseNetworkText(const std::string& text, const std::string& file);

// Reads `path` as text format or thesis XML (not yet validated), counting its bytes in
// `budget` when given.
pb::Network ReadNetworkFile(const std::string& path, LoadBudget* budget = nullptr);

// Validates `proto` and builds the network, loading SubNetwork file references relative to
// ctx.base_dir. The nodes count in ctx.budget (a fresh one when null).
std::unique_ptr<Network> BuildNetwork(const pb::Network& proto, const BuildContext& ctx);

// Reads, validates and builds the network in `path`.
std::unique_ptr<Network> LoadNetwork(const std::string& path);

// The file format of `network` with its current values. SubNetwork file references stay
// references unless `inline_files`, which writes every nested network out in full (a
// self-contained network, as the coordinator sends to workers).
pb::Network NetworkToProto(const Network& network, bool inline_files);

// The canonical text of `proto`: fields at their defaults are left out, so that saving,
// loading and saving again gives the same bytes.
std::string NetworkToText(const pb::Network& proto);

}  // namespace cgnp

#endif  // CGNP_CGNP_NETWORK_IO_H_
