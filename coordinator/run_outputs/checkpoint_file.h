#ifndef CGNP_COORDINATOR_RUN_OUTPUTS_CHECKPOINT_FILE_H_
#define CGNP_COORDINATOR_RUN_OUTPUTS_CHECKPOINT_FILE_H_

#include <string>
#include <vector>

#include "proto/training.pb.h"
#include "run_outputs/generations_csv.h"

namespace cgnp {

// checkpoint.pb in a run folder: a pb::Checkpoint (common/proto/training.proto) in the
// binary wire format, written after every generation and round. What goes in it is the
// trainer's RunState (coordinator/run_state.h); this file only moves it to and from disk.
// Checkpoints of earlier versions parse: fields added since read as their proto3 defaults,
// which RunState interprets.
inline constexpr char kCheckpointFile[] = "checkpoint.pb";

// Writes `checkpoint` to `path` through a temporary file and a rename, so that an
// interruption leaves the previous checkpoint whole.
void WriteCheckpoint(const std::string& path, const pb::Checkpoint& checkpoint);

// Reads `path` and checks it belongs to the run of `config_hash`. Throws InputError naming
// the file when it is missing, not a checkpoint, or of another config or seed (naming both
// hashes and --force).
pb::Checkpoint ReadCheckpoint(const std::string& path, const std::string& config_hash);

// Reads `path` whichever run it belongs to: for readers that only look at a run in progress
// (the dashboard), never for one that continues it. Throws InputError naming the file when it
// is missing or not a checkpoint.
pb::Checkpoint ReadAnyCheckpoint(const std::string& path);

// The generations.csv rows so far that `checkpoint` holds. Throws InputError naming `where`
// and the row for one that does not parse.
std::vector<GenerationRow> CheckpointRows(const pb::Checkpoint& checkpoint, const std::string& where);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_RUN_OUTPUTS_CHECKPOINT_FILE_H_
