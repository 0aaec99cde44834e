#ifndef CGNP_COORDINATOR_RUN_OUTPUTS_NETWORK_FILES_H_
#define CGNP_COORDINATOR_RUN_OUTPUTS_NETWORK_FILES_H_

namespace cgnp {

// The networks a run folder holds, each self-contained protobuf text (NetworkToProto with
// nested networks inlined), written through a temporary file and a rename:
// - best.textproto: the best individual of the run (GA and hill climbing), at the end;
// - gen0_best.textproto: the best of generation 0, right after generation 0 is evaluated and
//   before its checkpoint, so that a folder with a checkpoint has it;
// - ga_best.textproto: the best of the final GA population, before hill climbing, when the
//   GA ends.
// Folders written before gen0_best and ga_best existed have best.textproto only; readers
// treat the other two as optional.
inline constexpr char kBestNetworkFile[] = "best.textproto";
inline constexpr char kGen0BestNetworkFile[] = "gen0_best.textproto";
inline constexpr char kGaBestNetworkFile[] = "ga_best.textproto";

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_RUN_OUTPUTS_NETWORK_FILES_H_
