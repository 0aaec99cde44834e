#ifndef CGNP_COORDINATOR_DISPATCH_SCHEDULE_H_
#define CGNP_COORDINATOR_DISPATCH_SCHEDULE_H_

#include <chrono>
#include <cstdint>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "evaluator.h"
#include "proto/training.pb.h"
#include "worker_registry.h"

namespace cgnp {

// The tasks of one EvaluateAll call and who holds each: which task goes to which worker,
// when, and when it goes back to the queue. Plain data: time is passed in, nothing is sent.
//
// - Tasks wait in one queue, lowest index first. Assign hands them out in passes over the
//   ready workers (by id): each pass gives a worker at most its share of what is left (so a
//   small generation is spread over every worker rather than queued at the first), at most
//   batch_size, and never more than its Window minus the tasks it holds.
// - A task never goes to a worker in its `avoid` set, and goes to a worker it failed on
//   only when it has failed on every worker known.
// - A task held past Deadline() goes back to the queue (a reassignment); its slow worker
//   keeps the slot until it answers. Requeue does the same for a task whose worker went.
// - Results are placed by index (task order), never by arrival: Complete fills the slot.
// - Evaluation times (RecordEvaluation) span calls; they size windows and deadlines only,
//   which move tasks between workers and never change a result.
// How many tasks a worker of `threads` evaluation threads may hold at once: its advertised
// `capacity`, but no more than about 20 ms of work per thread once the mean evaluation time
// is known (`mean_evaluation_s` > 0; at least 2 per thread), so that a generation's last
// tasks do not wait in one worker's queue while another is idle. (DispatchSchedule::Window;
// cgnp-scale-bench's model of dispatch uses it too.)
int TaskWindow(int threads, int capacity, double mean_evaluation_s);

class DispatchSchedule {
 public:
  using Clock = std::chrono::steady_clock;

  struct TaskState {
    bool done = false;
    std::string worker;             // "" when waiting to be assigned
    Clock::time_point assigned;
    int failures = 0;
    std::set<std::string> failed_on;
    std::set<std::string> sent_to;  // every worker it was given to
  };
  // Tasks (indices into the call's tasks) for one worker, to be sent as one batch.
  struct Assignment {
    std::string worker;
    std::vector<size_t> tasks;
  };
  // A task taken back from a worker that held it too long.
  struct Overdue {
    std::uint64_t task_id;
    std::string worker;
  };

  // `max_batch_tasks`: the most tasks one batch may carry (dds::MaxBatchTasks: batches stay
  // within the sample size workers take), beside the settings' batch_size.
  explicit DispatchSchedule(const pb::DispatchSettings& settings, size_t max_batch_tasks = SIZE_MAX);

  // Starts a call: every task waits. `tasks` must outlive the call (until Finish).
  void Begin(const std::vector<EvaluationTask>& tasks);
  // Ends the call: the results, in task order. The task table stays (for late Requeues).
  std::vector<TaskResult> Finish();

  // The index of task `task_id` in this call (or the last one), if it is one of its tasks.
  std::optional<size_t> IndexOf(std::uint64_t task_id) const;
  const TaskState& state(size_t i) const { return state_[i]; }
  bool all_done() const { return done_ == state_.size(); }
  size_t pending_count() const { return pending_.size(); }
  const std::set<size_t>& pending() const { return pending_; }

  // Hands out waiting tasks to `ready` workers (ids, in registry order, each eligible and
  // able to receive), recording them in each worker's in_flight.
  std::vector<Assignment> Assign(WorkerRegistry& registry, const std::vector<std::string>& ready,
                                 Clock::time_point now);
  // Takes back every task held past the deadline at `now`.
  std::vector<Overdue> TakeBackOverdue(const WorkerRegistry& registry, Clock::time_point now);
  // Puts a held task back in the queue (its worker went); false when it is not of this call,
  // done, or waiting already.
  bool Requeue(std::uint64_t task_id);

  // A valid result for task `i`: it is done and `result` takes its place.
  void Complete(size_t i, TaskResult result);
  // An error result for task `i` from `worker`: counts a failure (returned) and, when
  // `worker` held it, puts it back in the queue.
  int Fail(size_t i, const std::string& worker);
  // An evaluation took `seconds` (on whatever worker).
  void RecordEvaluation(double seconds);

  // Whether some eligible worker may take some waiting task.
  bool SomeWorkerForPending(const WorkerRegistry& registry) const;
  // How many tasks worker `status` may hold at once (TaskWindow, with the evaluation times
  // recorded so far).
  int Window(const dds::WorkerStatusMsg& status) const;
  // Seconds a task may be held: dispatch.task_timeout_s when set, else
  // max(reassign_bound_s, 4 x the slowest evaluation seen).
  double Deadline() const;

  std::uint64_t reassignments() const { return reassignments_; }

 private:
  bool MayTake(const std::string& worker, size_t i) const { return (*tasks_)[i].avoid.count(worker) == 0; }
  // Whether task `i` should go to `worker` now (see the class comment).
  bool Suits(const std::string& worker, size_t i, size_t known_workers) const;
  // Fills one batch for `worker`, at most `limit` tasks.
  std::vector<size_t> Take(const std::string& worker, WorkerRegistry::Worker& w, size_t limit, size_t known_workers,
                           Clock::time_point now);

  pb::DispatchSettings settings_;
  size_t max_batch_tasks_;
  const std::vector<EvaluationTask>* tasks_ = nullptr;
  std::map<std::uint64_t, size_t> index_of_;   // task id -> index
  std::vector<TaskState> state_;
  std::set<size_t> pending_;                   // waiting for a worker, lowest task first
  std::vector<TaskResult> results_;
  size_t done_ = 0;
  double slowest_evaluation_s_ = 0;
  double mean_evaluation_s_ = 0;               // moving average; 0 until the first result
  std::uint64_t reassignments_ = 0;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DISPATCH_SCHEDULE_H_
