#include "service/task_queue.h"

#include <algorithm>

namespace cgnp {

void TaskQueue::Push(const std::string& run_id, Job job) {
  genome_bytes_ += job.genome.size() * sizeof(double);
  queues_[run_id].push_back(std::move(job));
  ++size_;
}

std::pair<std::string, TaskQueue::Job> TaskQueue::Pop() {
  auto it = queues_.upper_bound(last_run_);
  if (it == queues_.end()) it = queues_.begin();
  std::pair<std::string, Job> out{it->first, std::move(it->second.front())};
  it->second.pop_front();
  if (it->second.empty()) queues_.erase(it);
  last_run_ = out.first;
  --size_;
  genome_bytes_ -= out.second.genome.size() * sizeof(double);
  return out;
}

int TaskQueue::DropRun(const std::string& run_id, const RunEvaluator* evaluator) {
  const auto it = queues_.find(run_id);
  if (it == queues_.end()) return 0;
  std::deque<Job>& jobs = it->second;
  const auto kept = std::stable_partition(jobs.begin(), jobs.end(), [&](const Job& j) { return j.evaluator.get() != evaluator; });
  const int dropped = static_cast<int>(jobs.end() - kept);
  for (auto j = kept; j != jobs.end(); ++j) genome_bytes_ -= j->genome.size() * sizeof(double);
  jobs.erase(kept, jobs.end());
  size_ -= dropped;
  if (jobs.empty()) queues_.erase(it);
  return dropped;
}

int TaskQueue::Clear() {
  const int dropped = size_;
  queues_.clear();
  size_ = 0;
  genome_bytes_ = 0;
  return dropped;
}

}  // namespace cgnp
