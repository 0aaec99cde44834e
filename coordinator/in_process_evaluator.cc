#include "in_process_evaluator.h"

namespace cgnp {

InProcessEvaluator::InProcessEvaluator(const pb::RunDefinition& definition, int threads, int max_failures,
                                       const std::atomic<bool>* interrupted)
    : evaluator_(definition), pool_(threads), max_failures_(max_failures), interrupted_(interrupted) {}

std::vector<TaskResult> InProcessEvaluator::EvaluateAll(const std::vector<EvaluationTask>& tasks) {
  std::vector<TaskResult> results(tasks.size());
  for (size_t i = 0; i < tasks.size(); ++i)
    pool_.Submit([this, &tasks, &results, i] {
      if (interrupted_ && *interrupted_) return;
      for (int attempt = 0; attempt < max_failures_; ++attempt) {
        results[i] = evaluator_.Evaluate(tasks[i].genome, tasks[i].block);
        if (results[i].ok) break;
      }
    });
  pool_.Wait();
  if (interrupted_ && *interrupted_) throw Interrupted();
  for (size_t i = 0; i < tasks.size(); ++i)
    if (!results[i].ok)
      throw RunFailure("task " + std::to_string(tasks[i].task_id) + " failed " + std::to_string(max_failures_) +
                       " times: " + results[i].error);
  return results;
}

}  // namespace cgnp
