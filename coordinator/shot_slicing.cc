#include "shot_slicing.h"

#include <algorithm>
#include <cmath>

#include "scenarios/shot_blocks.h"

namespace cgnp {
namespace {

constexpr int kBlockBits = 8;
constexpr std::uint64_t kMaxTaskId = std::uint64_t{1} << 48;

// The result of a task from its blocks' results, in block order.
TaskResult Reduce(const pb::Scenario& scenario, const std::vector<const TaskResult*>& blocks) {
  TaskResult out;
  std::vector<double> records;
  for (const TaskResult* b : blocks) {
    out.seconds += b->seconds;
    if (!b->worker.empty() &&
        std::find(out.block_workers.begin(), out.block_workers.end(), b->worker) == out.block_workers.end())
      out.block_workers.push_back(b->worker);
    if (!b->ok) {
      out.error = "a shot slice failed: " + b->error;
      return out;
    }
    records.insert(records.end(), b->block_records.begin(), b->block_records.end());
  }
  if (!out.block_workers.empty()) out.worker = out.block_workers.front();
  try {
    const Evaluation e = ReduceBlocks(scenario, records);
    if (!std::isfinite(e.fitness)) {
      out.error = "the fitness is not a finite number";
      return out;
    }
    out.ok = true;
    out.fitness = e.fitness;
    out.metrics = e.metrics;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace

SlicingEvaluator::SlicingEvaluator(Evaluator& inner, const pb::Scenario& scenario, int slices,
                                   std::function<int()> workers)
    : EvaluatorAround(inner), scenario_(scenario), slices_(slices),
      runs_(slices == 1 ? 1 : IndependentRunCount(scenario)), workers_(std::move(workers)) {}

int AutoSlices(int workers, std::size_t tasks, int runs) {
  if (tasks == 0) return 1;
  const std::size_t wanted = (2 * static_cast<std::size_t>(std::max(0, workers)) + tasks - 1) / tasks;
  const std::size_t most = static_cast<std::size_t>(std::min(runs, SlicingEvaluator::kMaxSlices));
  return static_cast<int>(std::clamp<std::size_t>(wanted, 1, std::max<std::size_t>(1, most)));
}

std::uint64_t BlockTaskId(std::uint64_t task_id, int block) {
  if (task_id >= kMaxTaskId) throw RunFailure("task id " + std::to_string(task_id) + " is too large to slice");
  return (task_id << kBlockBits) | static_cast<std::uint64_t>(block);
}

std::vector<TaskResult> SlicingEvaluator::EvaluateAll(const std::vector<EvaluationTask>& tasks) {
  const int k = slices_ == 0 ? AutoSlices(workers_(), tasks.size(), runs_) : std::min(slices_, runs_);
  if (k <= 1) return inner_.EvaluateAll(tasks);
  const std::vector<ShotBlock> split = SplitRuns(runs_, k);
  std::vector<EvaluationTask> blocks;
  for (const EvaluationTask& t : tasks)
    for (size_t b = 0; b < split.size(); ++b)
      blocks.push_back({BlockTaskId(t.task_id, static_cast<int>(b)), t.genome, t.avoid, split[b]});
  const std::vector<TaskResult> answers = inner_.EvaluateAll(blocks);
  sliced_tasks_ += tasks.size();
  blocks_ += blocks.size();
  std::vector<TaskResult> results;
  for (size_t i = 0; i < tasks.size(); ++i) {
    std::vector<const TaskResult*> of_task;
    for (size_t b = 0; b < split.size(); ++b) of_task.push_back(&answers[i * split.size() + b]);
    results.push_back(Reduce(scenario_, of_task));
    // Blocks come back ok (the inner evaluator retries failures, then fails the run), so
    // a task that does not reduce has blocks that do not fit together: no result to trust.
    if (!results.back().ok)
      throw RunFailure("task " + std::to_string(tasks[i].task_id) + ": " + results.back().error);
  }
  return results;
}

nlohmann::json SlicingEvaluator::Counters() const {
  nlohmann::json counters = inner_.Counters();
  if (slices_ == 1) return counters;   // as without slicing
  counters["sliced_tasks"] = sliced_tasks_;
  counters["shot_slices"] = blocks_;
  return counters;
}

}  // namespace cgnp
