#include "service/faulty_evaluator.h"

#include <chrono>
#include <cmath>
#include <csignal>
#include <numeric>
#include <thread>

namespace cgnp {
namespace {

void Die() { std::raise(SIGKILL); }

void Hang() {
  for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
}

}  // namespace

FaultyEvaluator::FaultyEvaluator(std::shared_ptr<TaskEvaluator> inner, TestFaults faults,
                                 std::shared_ptr<spdlog::logger> log, Actions actions)
    : inner_(std::move(inner)), faults_(faults), log_(std::move(log)), actions_(std::move(actions)) {
  if (!actions_.die) actions_.die = Die;
  if (!actions_.hang) actions_.hang = Hang;
  if (faults_.crash_after > 0) log_->warn("--test-crash-after {}: will kill itself", faults_.crash_after);
  if (faults_.hang_after > 0) log_->warn("--test-hang-after {}: one evaluation will hang", faults_.hang_after);
  if (faults_.noop_evaluation) log_->warn("--test-noop-evaluation: no simulation, fitness = sum of the genome");
  if (faults_.cost.mean_ms > 0)
    log_->warn("--test-cost-ms {} --test-cost-sigma {}: each no-op evaluation sleeps for its synthetic cost",
               faults_.cost.mean_ms, faults_.cost.sigma);
  if (faults_.wrong_fitness) log_->warn("--test-wrong-fitness: every fitness is off by +1");
}

void FaultyEvaluator::Received(std::uint64_t received, std::uint64_t task_id) {
  if (faults_.crash_after > 0 && received == static_cast<std::uint64_t>(faults_.crash_after)) {
    log_->warn("--test-crash-after {}: task {} arrived; killing myself", faults_.crash_after, task_id);
    log_->flush();
    actions_.die();
  }
  inner_->Received(received, task_id);
}

TaskResult FaultyEvaluator::Noop(const Task& task) const {
  const auto start = std::chrono::steady_clock::now();
  TaskResult r;
  const double cost = SyntheticCostSeconds(task.task_id, faults_.cost);
  if (cost > 0) std::this_thread::sleep_for(std::chrono::duration<double>(cost));
  r.fitness = std::accumulate(task.genome.begin(), task.genome.end(), 0.0);
  r.ok = std::isfinite(r.fitness);
  if (!r.ok) r.error = "the fitness is not a finite number";
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

TaskResult FaultyEvaluator::Evaluate(const Task& task) const {
  if (faults_.hang_after > 0 && task.taken == static_cast<std::uint64_t>(faults_.hang_after)) {
    log_->warn("--test-hang-after {}: this evaluation thread hangs on task {} of run {}", task.taken, task.task_id,
               task.run_id);
    actions_.hang();
  }
  TaskResult r = faults_.noop_evaluation ? Noop(task) : inner_->Evaluate(task);
  if (faults_.wrong_fitness && r.ok) {
    r.fitness += 1.0;
    for (double& v : r.block_records) v += 1.0;   // a shot slice's answer is its records
  }
  if (faults_.fail_tasks) {   // the rest of the result stays: its time still counts
    r.ok = false;
    r.error = "--test-fail-tasks: this worker fails every task";
  }
  return r;
}

}  // namespace cgnp
