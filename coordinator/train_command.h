#ifndef CGNP_COORDINATOR_TRAIN_COMMAND_H_
#define CGNP_COORDINATOR_TRAIN_COMMAND_H_

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

namespace cgnp {

struct TrainOptions {
  std::string config;
  std::string out;
  std::string preset;
  std::optional<std::uint64_t> seed;
  int local_workers = 0;
  bool in_process = false;
  int threads = 0;          // in-process threads; 0: the usable cores
  bool resume = false;
  bool force = false;
  int domain = 0;
  std::string dds_config;
  std::string worker_binary;   // for --local-workers; default: cgnp-worker beside this binary
  std::optional<double> verify_fraction;   // overrides dispatch.verify_fraction
  std::optional<std::string> shot_slices;  // "auto" or K: overrides dispatch.shot_slices
  std::optional<std::string> optimizer;   // overrides ga.optimizer (kept in summary.json)
  int seeds = 1;            // independent runs of GA seeds seed, seed+1, ... (seeded_training.h)
};

// `cgnp-coordinator train`: exit status 0 when the run finished, 2 for bad input, 3 when
// the run failed (tasks failing, no worker), 130 when interrupted (the checkpoint stands).
// With options.seeds > 1, RunSeededTraining.
int RunTrain(const TrainOptions& options);

// Makes options.out ready: a non-empty folder is refused unless resuming (then it must hold
// `resume_file`, e.g. checkpoint.pb) or forced (then it is emptied). Throws InputError.
void PrepareOutDir(const TrainOptions& options, const std::string& resume_file);

// From now on SIGINT and SIGTERM set the returned flag (a second SIGINT ends the process).
const std::atomic<bool>& CatchInterrupts();

// The command that resumes the run `options` started.
std::string ResumeCommand(const TrainOptions& options);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_TRAIN_COMMAND_H_
