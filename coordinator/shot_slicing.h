#ifndef CGNP_COORDINATOR_SHOT_SLICING_H_
#define CGNP_COORDINATOR_SHOT_SLICING_H_

#include <cstdint>
#include <functional>

#include "evaluator.h"
#include "proto/scenario.pb.h"

namespace cgnp {

// Shot slices (issue 15, "Beyond the population"), around the evaluator that farms tasks
// out (DdsDispatcher, with ResultVerifier inside this when verifying; or in-process):
// each task is cut into K blocks of its scenario's runs (task/shot_block.h, SplitRuns), the
// blocks are evaluated as tasks of their own (on any workers, in any order), and each task's
// result is reduced from its blocks' records in run order (scenarios/shot_blocks.h), so it
// is bit-identical to the task evaluated whole, for every K and any worker count. Results
// come back in task order as from any evaluator; a reduced result names every block's
// worker (TaskResult::block_workers), so a worker quarantined later has every result it took
// part in evaluated again (Trainer::RedoQuarantinedResults). Blocks whose records do not
// reduce (too few or too many for the scenario's runs) stop the run (RunFailure).
//
// A block travels under its task's id shifted up 8 bits with the block's number below
// (BlockTaskId): unique in the run, and clear of the verifier's copy byte (bits 56..63).
class SlicingEvaluator : public EvaluatorAround {
 public:
  // The largest K: a block's number fits in the id's low byte.
  static constexpr int kMaxSlices = 256;

  // `slices`: K >= 1 blocks per task (K = 1 passes tasks through whole), or 0 for auto
  // (AutoSlices at every call, with `workers()` workers). `scenario` (resolved) must have
  // independent runs when K != 1.
  SlicingEvaluator(Evaluator& inner, const pb::Scenario& scenario, int slices, std::function<int()> workers);

  std::vector<TaskResult> EvaluateAll(const std::vector<EvaluationTask>& tasks) override;
  nlohmann::json Counters() const override;

 private:
  pb::Scenario scenario_;
  int slices_;
  int runs_;
  std::function<int()> workers_;
  std::uint64_t sliced_tasks_ = 0, blocks_ = 0;
};

// Auto's K for a call of `tasks` tasks with `workers` workers and `runs` runs per evaluation:
// enough blocks for two per worker, ceil(2 x workers / tasks), at least 1 and at most runs
// and kMaxSlices. A call with at least twice as many tasks as workers is not sliced: every
// worker has work already, and whole tasks cost no reduction.
int AutoSlices(int workers, std::size_t tasks, int runs);

// The id block `block` of task `task_id` travels under. Throws RunFailure past 2^48 tasks.
std::uint64_t BlockTaskId(std::uint64_t task_id, int block);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_SHOT_SLICING_H_
