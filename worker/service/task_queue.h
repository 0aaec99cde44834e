#ifndef CGNP_WORKER_SERVICE_TASK_QUEUE_H_
#define CGNP_WORKER_SERVICE_TASK_QUEUE_H_

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "cgnp/genome.h"
#include "scenarios/run_evaluator.h"

namespace cgnp {

// The tasks waiting for an evaluation thread: a FIFO per run, taken round-robin across runs
// (in run id order, after the run served last), so that a run with a long queue does not
// starve the others. Not thread-safe: WorkerService guards it with its mutex.
class TaskQueue {
 public:
  struct Job {
    std::uint64_t task_id = 0;
    Genome genome;
    std::shared_ptr<const RunEvaluator> evaluator;
    std::optional<ShotBlock> block = {};   // a shot slice (TaskMsg's block); none: the whole evaluation
  };

  void Push(const std::string& run_id, Job job);
  // The next job and its run. Requires !empty().
  std::pair<std::string, Job> Pop();
  // Drops the jobs of `run_id` that use `evaluator` (its run ended; a run of the same id
  // published anew keeps its own); returns how many.
  int DropRun(const std::string& run_id, const RunEvaluator* evaluator);
  // Drops every job; returns how many.
  int Clear();

  bool empty() const { return queues_.empty(); }
  int size() const { return size_; }
  // The bytes of the queued jobs' genomes (what the worker's memory bound counts).
  std::size_t genome_bytes() const { return genome_bytes_; }

 private:
  std::map<std::string, std::deque<Job>> queues_;   // no empty queues
  std::string last_run_;                            // the run served last
  int size_ = 0;
  std::size_t genome_bytes_ = 0;
};

}  // namespace cgnp

#endif  // CGNP_WORKER_SERVICE_TASK_QUEUE_H_
