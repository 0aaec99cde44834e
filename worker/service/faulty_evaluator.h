#ifndef CGNP_WORKER_SERVICE_FAULTY_EVALUATOR_H_
#define CGNP_WORKER_SERVICE_FAULTY_EVALUATOR_H_

#include <cstdint>
#include <functional>
#include <memory>

#include <spdlog/logger.h>

#include "service/task_evaluator.h"
#include "task/synthetic_cost.h"

namespace cgnp {

// The faults `cgnp-worker serve`'s hidden --test-* switches ask for, which the integration
// tests use to play dying, hanging, broken and lying workers. 0 / false: off.
struct TestFaults {
  int crash_after = 0;          // --test-crash-after N: SIGKILL as the N-th task arrives, before evaluating it
  int hang_after = 0;           // --test-hang-after N: the thread that takes the N-th task blocks forever
  bool noop_evaluation = false; // --test-noop-evaluation: no simulation; ok, fitness = the sum of the genome
  bool wrong_fitness = false;   // --test-wrong-fitness: every ok result's fitness + 1.0 (a lying worker)
  bool fail_tasks = false;      // --test-fail-tasks: every task gives an error result
  // --test-cost-ms M --test-cost-sigma S, with --test-noop-evaluation: each task sleeps for
  // its synthetic cost (task/synthetic_cost.h) before answering, for the scale model.
  SyntheticCost cost = {};

  bool any() const { return crash_after > 0 || hang_after > 0 || noop_evaluation || wrong_fitness || fail_tasks; }
};

// A TaskEvaluator around another that injects TestFaults; the serve command puts it in
// front of the real one when a --test-* switch is given. Counting is by the service's
// numbers (TaskEvaluator::Received's `received`, Task::taken), so which task a fault hits
// does not depend on thread timing. How it dies and hangs can be replaced, for its tests.
class FaultyEvaluator final : public TaskEvaluator {
 public:
  struct Actions {
    std::function<void()> die;    // default: raise SIGKILL
    std::function<void()> hang;   // default: sleep forever
  };

  // Logs which faults are on.
  FaultyEvaluator(std::shared_ptr<TaskEvaluator> inner, TestFaults faults, std::shared_ptr<spdlog::logger> log,
                  Actions actions = {});

  void Received(std::uint64_t received, std::uint64_t task_id) override;
  TaskResult Evaluate(const Task& task) const override;

 private:
  TaskResult Noop(const Task& task) const;

  std::shared_ptr<TaskEvaluator> inner_;
  TestFaults faults_;
  std::shared_ptr<spdlog::logger> log_;
  Actions actions_;
};

}  // namespace cgnp

#endif  // CGNP_WORKER_SERVICE_FAULTY_EVALUATOR_H_
