#ifndef CGNP_WORKER_SERVICE_WORKER_SERVICE_H_
#define CGNP_WORKER_SERVICE_WORKER_SERVICE_H_

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/logger.h>

#include "dds/entity.h"
#include "dds/messages.h"
#include "service/result_outbox.h"
#include "service/run_registry.h"
#include "service/status_throttle.h"
#include "service/task_evaluator.h"
#include "util/log_limiter.h"

namespace cgnp {

struct WorkerOptions {
  int threads = 1;            // evaluation threads
  int capacity = 0;           // tasks per run at once (--capacity); 0: 32 x threads
  int domain = 0;             // DDS domain id
  std::string dds_config;     // --dds-config; empty: SelectDdsConfig's choice (loopback default)
  std::string worker_id;      // empty: DefaultWorkerId()
  std::string fingerprint;    // the build fingerprint it advertises and serves; empty: this build's
};

// "host:pid:random hex".
std::string DefaultWorkerId();

// The evaluation service behind `cgnp-worker serve`: a stateless worker on one DDS domain.
//
// - Learns run definitions from cgnp_run_definition (transient-local, keyed by run_id) and
//   keeps one RunEvaluator per (run_id, content_hash): a new definition of a run replaces the
//   old one, a disposed (or writerless) run is forgotten and its queued tasks dropped. Runs
//   whose build fingerprint or protocol version differ from this build's, or whose
//   definition does not parse or build, are logged once and their tasks get error results.
// - Takes the TaskBatch samples addressed to its worker_id (a filter on the topic drops the
//   others before they are stored) and answers every task with exactly one Result, batched
//   per run in ResultBatch samples. A task whose run is not known yet waits up to 5 s for its
//   definition (definitions and tasks travel on different topics), then gets "unknown run
//   <id>", or "run definition <hash> not known" when the run is known with another hash
//   (hashes in hex). Bad genomes, exceptions and NaN fitness become ok = false with the
//   reason, never a crash.
// - Keeps a FIFO queue per run; the evaluation threads take tasks round-robin across runs,
//   so a run with a long queue does not starve the others.
// - Publishes its WorkerStatus (keyed by worker_id): at start, when the tasks in hand cross
//   zero or change by a quarter of the capacity (at most every 100 ms), and at least every
//   2 s. `capacity` (32 x threads unless set; the coordinator sends fewer when evaluations are slow) is the number of tasks the coordinator should give it PER
//   RUN at once (enough to keep every thread busy while results travel back); `in_hand`
//   counts the tasks it holds over all runs (waiting for a definition, queued or running).
//   The instance is disposed when the service stops. It carries the samples dropped so far
//   (samples_dropped, and by kind in `drops`), as the status's heartbeat finds them.
// - Stays under 512 MB whatever it is sent (dds/sample_limits.h): samples larger than
//   dds::kMaxSampleBytes are dropped by Cyclone before they are stored (Internal/MaxSampleSize,
//   set for this process whatever the config), its readers hold at most
//   dds::kReaderMaxSamples samples not yet taken, at most 64 runs are known at once (RunRegistry), and
//   a batch that would take the genomes it holds past dds::kMaxHeldGenomeBytes is dropped
//   unanswered (counted as "excess"), as one beyond the capacity is.
//
// All DDS calls are made on the thread that calls Run(); the evaluation threads hand results
// back through a mutex-protected list and a guard condition. The policies are plain classes:
// RunRegistry (runs), TaskQueue (queueing), ResultOutbox (sending), StatusThrottle (status);
// evaluation goes through a TaskEvaluator (RunTaskEvaluator unless the caller gives another,
// such as serve's FaultyEvaluator).
class WorkerService {
 public:
  // Chooses the DDS config (SelectDdsConfig: --dds-config, CYCLONEDDS_URI, else loopback)
  // and creates the participant, readers, writers and threads. Throws InputError for a bad
  // option or config, std::runtime_error when DDS refuses.
  explicit WorkerService(WorkerOptions options, std::shared_ptr<spdlog::logger> log = nullptr,
                         std::shared_ptr<TaskEvaluator> evaluator = nullptr);
  ~WorkerService();
  WorkerService(const WorkerService&) = delete;
  WorkerService& operator=(const WorkerService&) = delete;

  // Serves until Stop() is called; then stops taking tasks, gives running evaluations a
  // short grace (1 s) to finish and sends their results, disposes the status instance and
  // deletes the participant. Evaluations still running after the grace are abandoned: their
  // threads are detached (see abandoned_threads()).
  void Run();

  // Asks Run() to return; thread-safe, may be called before Run() (then Run() returns at
  // once). Not async-signal-safe: call it from a thread that a signal handler wakes.
  void Stop();

  const std::string& worker_id() const { return options_.worker_id; }
  const std::string& dds_config() const { return dds_config_; }
  int capacity() const { return dds::TaskCapacity(options_.capacity, options_.threads); }

  // True when Run() returned with evaluation threads still busy (a hung or long evaluation):
  // the caller should end the process with _exit rather than run static destructors under
  // them.
  bool abandoned_threads() const { return abandoned_; }

  // The state the evaluation threads share with the service; defined in the .cc. Owned
  // through a shared_ptr so that abandoned threads never outlive it.
  struct Shared;

 private:
  struct Pending {
    dds::TaskBatchMsg batch;
    std::string sender;   // the participant GUID of the batch's writer
    std::chrono::steady_clock::time_point deadline;
  };

  // `options` checked (InputError) and its defaults filled in.
  static WorkerOptions Checked(WorkerOptions options);
  void HandleRunDefinitions();
  void Forget(const std::string& run_id, const RunRegistry::Change& change);
  // Forgets the runs whose publisher is gone (at most every 500 ms).
  void ForgetGoneRuns(std::chrono::steady_clock::time_point now);
  void HandleTasks();
  // Whether `batch` may be taken at all: its size within the capacity, and room for it.
  bool Acceptable(const dds::TaskBatchMsg& batch, std::chrono::steady_clock::time_point now);
  // The participant GUID behind a task batch's writer (cached).
  std::string TaskSender(dds_instance_handle_t publication);
  // Logs one line about dropped samples of `kind`, rate-limited (LogLimiter).
  void LogDrop(const std::string& kind, const std::string& text, std::chrono::steady_clock::time_point now);
  // Counts one sample of `kind` dropped (the status's samples_dropped and drops), and logs it.
  void Dropped(const std::string& kind, const std::string& text, std::chrono::steady_clock::time_point now);
  // The genome bytes this worker holds: waiting for a definition, queued and running.
  std::size_t HeldGenomeBytes() const;
  // Queues the pending batches whose definition is known; answers those that cannot be
  // served (rejected run, or waited long enough).
  void ResolvePending(std::chrono::steady_clock::time_point now);
  // Queues `batch` for evaluation, or answers it with errors; false when its run is not
  // known (yet).
  bool Dispatch(const dds::TaskBatchMsg& batch, const std::string& sender, bool waited_enough);
  void ErrorResults(const dds::TaskBatchMsg& batch, const std::string& error);
  void FlushResults(std::chrono::steady_clock::time_point now);
  int InHand() const;
  std::uint64_t SamplesDropped() const;   // over every kind of drops_
  void MaybeWriteStatus(std::chrono::steady_clock::time_point now, bool force);
  std::chrono::steady_clock::time_point NextWakeUp(std::chrono::steady_clock::time_point now) const;
  void Shutdown();

  WorkerOptions options_;
  std::shared_ptr<spdlog::logger> log_;
  std::string dds_config_;
  std::string host_;
  int protocol_version_ = 1;

  dds::Entity participant_;
  dds::Entity definition_topic_, task_topic_, result_topic_, status_topic_;
  dds::Entity definition_reader_, task_reader_;
  dds::Entity result_writer_, status_writer_;
  dds::Entity definition_condition_, task_condition_, guard_, waitset_;

  std::shared_ptr<TaskEvaluator> evaluator_;
  std::shared_ptr<Shared> shared_;
  std::vector<std::thread> threads_;

  RunRegistry runs_;
  std::vector<Pending> pending_;           // batches waiting for their run's definition
  int pending_tasks_ = 0;
  std::size_t pending_bytes_ = 0;          // their genomes' bytes
  std::uint64_t tasks_received_ = 0;
  std::map<dds_instance_handle_t, std::string> task_senders_;   // task writers seen
  // Tasks of the batches dropped unanswered: another participant's run, or beyond the
  // capacity or the memory bound (for the log lines).
  std::uint64_t foreign_tasks_ = 0, excess_tasks_ = 0;
  std::map<std::string, std::uint64_t> drops_;   // samples dropped, by kind (Dropped)
  LogLimiter drop_log_;
  std::chrono::steady_clock::time_point next_gone_check_{};

  ResultOutbox outbox_;
  StatusThrottle throttle_;
  dds::WorkerStatusMsg last_status_;

  std::atomic<bool> stop_{false};
  std::atomic<dds_entity_t> stop_guard_{0};   // guard_, for Stop() from other threads
  bool abandoned_ = false;
  bool shut_down_ = false;
};

}  // namespace cgnp

#endif  // CGNP_WORKER_SERVICE_WORKER_SERVICE_H_
