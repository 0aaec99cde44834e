#include "dispatch_schedule.h"

#include <algorithm>
#include <cmath>

namespace cgnp {

DispatchSchedule::DispatchSchedule(const pb::DispatchSettings& settings, size_t max_batch_tasks)
    : settings_(settings), max_batch_tasks_(max_batch_tasks) {}

void DispatchSchedule::Begin(const std::vector<EvaluationTask>& tasks) {
  tasks_ = &tasks;
  index_of_.clear();
  state_.assign(tasks.size(), TaskState{});
  pending_.clear();
  for (size_t i = 0; i < tasks.size(); ++i) {
    index_of_[tasks[i].task_id] = i;
    pending_.insert(i);
  }
  results_.assign(tasks.size(), TaskResult{});
  done_ = 0;
}

std::vector<TaskResult> DispatchSchedule::Finish() {
  tasks_ = nullptr;
  return std::move(results_);
}

std::optional<size_t> DispatchSchedule::IndexOf(std::uint64_t task_id) const {
  const auto found = index_of_.find(task_id);
  if (found == index_of_.end()) return std::nullopt;
  return found->second;
}

bool DispatchSchedule::Suits(const std::string& worker, size_t i, size_t known_workers) const {
  if (!MayTake(worker, i)) return false;
  // Prefer tasks that did not already fail on this worker.
  return !state_[i].failed_on.count(worker) || state_[i].failed_on.size() >= known_workers;
}

std::vector<size_t> DispatchSchedule::Take(const std::string& worker, WorkerRegistry::Worker& w, size_t limit,
                                           size_t known_workers, Clock::time_point now) {
  std::vector<size_t> taken;
  for (auto it = pending_.begin(); it != pending_.end() && taken.size() < limit;) {
    const size_t i = *it;
    if (!Suits(worker, i, known_workers)) {
      ++it;
      continue;
    }
    taken.push_back(i);
    state_[i].worker = worker;
    state_[i].sent_to.insert(worker);
    state_[i].assigned = now;
    w.in_flight.insert((*tasks_)[i].task_id);
    it = pending_.erase(it);
  }
  return taken;
}

std::vector<DispatchSchedule::Assignment> DispatchSchedule::Assign(WorkerRegistry& registry,
                                                                   const std::vector<std::string>& ready,
                                                                   Clock::time_point now) {
  std::vector<Assignment> out;
  if (ready.empty()) return out;
  bool sent = true;
  while (sent && !pending_.empty()) {
    sent = false;
    const size_t share = (pending_.size() + ready.size() - 1) / ready.size();
    for (const std::string& id : ready) {
      if (pending_.empty()) break;
      WorkerRegistry::Worker& w = *registry.Find(id);
      const int free = Window(w.status) - static_cast<int>(w.in_flight.size());
      if (free <= 0) continue;
      const size_t limit =
          std::min({static_cast<size_t>(free), static_cast<size_t>(settings_.batch_size()), max_batch_tasks_, share});
      std::vector<size_t> taken = Take(id, w, limit, registry.size(), now);
      if (taken.empty()) continue;
      out.push_back({id, std::move(taken)});
      sent = true;
    }
  }
  return out;
}

std::vector<DispatchSchedule::Overdue> DispatchSchedule::TakeBackOverdue(const WorkerRegistry& registry,
                                                                         Clock::time_point now) {
  std::vector<Overdue> out;
  const double deadline = Deadline();
  for (const auto& [id, w] : registry.workers())
    for (std::uint64_t task_id : w.in_flight) {
      const std::optional<size_t> i = IndexOf(task_id);
      if (!i) continue;
      TaskState& t = state_[*i];
      if (t.done || t.worker != id) continue;   // already given to another
      if (std::chrono::duration<double>(now - t.assigned).count() <= deadline) continue;
      // The slow worker keeps the slot until it answers: it gets no more work meanwhile.
      t.worker.clear();
      pending_.insert(*i);
      ++reassignments_;
      out.push_back({task_id, id});
    }
  return out;
}

bool DispatchSchedule::Requeue(std::uint64_t task_id) {
  const std::optional<size_t> i = IndexOf(task_id);
  if (!i) return false;   // of an earlier call: nothing waits for it
  TaskState& t = state_[*i];
  if (t.done || t.worker.empty()) return false;
  t.worker.clear();
  pending_.insert(*i);
  ++reassignments_;
  return true;
}

void DispatchSchedule::Complete(size_t i, TaskResult result) {
  TaskState& t = state_[i];
  t.done = true;
  t.worker.clear();
  pending_.erase(i);
  results_[i] = std::move(result);
  ++done_;
}

int DispatchSchedule::Fail(size_t i, const std::string& worker) {
  TaskState& t = state_[i];
  ++t.failures;
  t.failed_on.insert(worker);
  if (t.worker == worker) {   // not counted as a reassignment: it came back by itself
    t.worker.clear();
    pending_.insert(i);
  }
  return t.failures;
}

void DispatchSchedule::RecordEvaluation(double seconds) {
  slowest_evaluation_s_ = std::max(slowest_evaluation_s_, seconds);
  mean_evaluation_s_ = mean_evaluation_s_ == 0 ? seconds : 0.95 * mean_evaluation_s_ + 0.05 * seconds;
}

bool DispatchSchedule::SomeWorkerForPending(const WorkerRegistry& registry) const {
  for (size_t i : pending_)
    for (const auto& [id, w] : registry.workers())
      if (WorkerRegistry::Eligible(w) && MayTake(id, i)) return true;
  return false;
}

int TaskWindow(int threads, int capacity, double mean_evaluation_s) {
  constexpr double kWorkPerThread = 0.02;   // seconds of work queued per thread
  threads = std::max(1, threads);
  int window = 2 * threads;
  if (mean_evaluation_s > 0)
    window = std::max(window, static_cast<int>(threads * std::ceil(kWorkPerThread / mean_evaluation_s)));
  return std::min(window, capacity);
}

int DispatchSchedule::Window(const dds::WorkerStatusMsg& status) const {
  return TaskWindow(status.threads, status.capacity, mean_evaluation_s_);
}

double DispatchSchedule::Deadline() const {
  if (settings_.task_timeout_s() > 0) return settings_.task_timeout_s();
  return std::max(settings_.reassign_bound_s(), 4 * slowest_evaluation_s_);
}

}  // namespace cgnp
