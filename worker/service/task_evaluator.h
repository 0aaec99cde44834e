#ifndef CGNP_WORKER_SERVICE_TASK_EVALUATOR_H_
#define CGNP_WORKER_SERVICE_TASK_EVALUATOR_H_

#include <cstdint>
#include <optional>
#include <string>

#include "cgnp/genome.h"
#include "scenarios/run_evaluator.h"

namespace cgnp {

// How WorkerService evaluates the tasks it is given. The service calls Received on its DDS
// thread for each task addressed to it, in arrival order, before doing anything else with
// it; and Evaluate on its evaluation threads, any number at once. It is the seam for
// `cgnp-worker serve`'s test faults (FaultyEvaluator), so that the service has none.
class TaskEvaluator {
 public:
  struct Task {
    const std::string& run_id;
    std::uint64_t task_id;
    const Genome& genome;
    const RunEvaluator& run;   // the evaluator of the task's run
    std::uint64_t taken;       // its place in the order the threads took tasks: 1, 2, ...
    std::optional<ShotBlock> block = {};   // a shot slice: its runs alone (RunEvaluator::Evaluate)
  };

  virtual ~TaskEvaluator() = default;

  // `received`: the tasks received so far, this one included.
  virtual void Received(std::uint64_t /*received*/, std::uint64_t /*task_id*/) {}
  // Thread-safe; never throws: a task that cannot be evaluated gives ok = false and why.
  virtual TaskResult Evaluate(const Task& task) const = 0;
};

// The evaluation itself: the run's RunEvaluator. An exception (RunEvaluator turns every
// evaluation error into a result; bad_alloc is what is left) becomes an error result.
class RunTaskEvaluator final : public TaskEvaluator {
 public:
  TaskResult Evaluate(const Task& task) const override;
};

}  // namespace cgnp

#endif  // CGNP_WORKER_SERVICE_TASK_EVALUATOR_H_
