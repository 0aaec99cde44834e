#include "service/worker_service.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <numeric>
#include <random>
#include <stdexcept>
#include <utility>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "cgnp.h"
#include "dds/dds_config.h"
#include "dds/topics.h"
#include "proto/training.pb.h"
#include "util/build_info.h"
#include "util/hash.h"
#include "util/input_error.h"

namespace cgnp {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

namespace {

// How long a task waits for its run's definition, which travels on another topic.
constexpr auto kDefinitionWait = 5s;
// Status: at most this often for a significant change, at least this often anyway.
constexpr auto kStatusMinInterval = 100ms;
constexpr auto kStatusHeartbeat = 2s;
// How long running evaluations may finish once the service stops.
constexpr auto kStopGrace = 1s;
// How long results are held while no results reader is matched.
constexpr auto kUnsentLimit = 10s;
// Results per ResultBatch sample, at most.
constexpr size_t kMaxResultsPerSample = 256;

std::string HostName() {
  char buffer[HOST_NAME_MAX + 1] = {0};
  if (::gethostname(buffer, sizeof buffer - 1) != 0) return "unknown-host";
  return buffer;
}

// Keeps only the task batches addressed to this worker (`arg`: its id), before they are
// stored in the reader. Key-only samples may come without the other strings.
bool ForThisWorker(const void* sample, void* arg) {
  const auto* batch = static_cast<const cgnp_TaskBatch*>(sample);
  const auto* id = static_cast<const std::string*>(arg);
  return batch->worker_id != nullptr && *id == batch->worker_id;
}

dds_duration_t ToDds(Clock::duration d) {
  if (d <= Clock::duration::zero()) return 0;
  return std::chrono::duration_cast<std::chrono::nanoseconds>(d).count();
}

}  // namespace

std::string DefaultWorkerId() {
  std::random_device random;
  char suffix[9];
  std::snprintf(suffix, sizeof suffix, "%08x", static_cast<unsigned>(random()));
  return HostName() + ":" + std::to_string(::getpid()) + ":" + suffix;
}

// --- The evaluation threads --------------------------------------------------------------

struct WorkerService::Shared {
  struct Job {
    std::uint64_t task_id = 0;
    Genome genome;
    std::shared_ptr<const RunEvaluator> evaluator;
  };

  std::mutex mutex;
  std::condition_variable work;   // a task was queued, or the service stops
  std::condition_variable idle;   // an evaluation finished
  std::map<std::string, std::deque<Job>> queues;   // FIFO per run; no empty queues
  std::string last_run;           // the run served last: round-robin cursor
  int queued = 0;
  int running = 0;
  std::uint64_t taken = 0;        // tasks taken by evaluation threads, ever
  std::uint64_t done = 0;         // results produced (errors included)
  bool stopping = false;          // threads take no more tasks
  bool closed = false;            // the guard condition may be gone
  std::vector<std::pair<std::string, dds::ResultMsg>> ready;   // (run_id, result)
  dds_entity_t guard = 0;

  int hang_after = 0;
  bool noop = false;
  bool wrong_fitness = false;
  bool fail_tasks = false;
  std::shared_ptr<spdlog::logger> log;

  // Under `mutex`: the next job, round-robin over the runs.
  std::pair<std::string, Job> PopLocked() {
    auto it = queues.upper_bound(last_run);
    if (it == queues.end()) it = queues.begin();
    std::pair<std::string, Job> out{it->first, std::move(it->second.front())};
    it->second.pop_front();
    if (it->second.empty()) queues.erase(it);
    last_run = out.first;
    --queued;
    return out;
  }

  // Under `mutex`: hands a result to the main thread.
  void PushLocked(const std::string& run_id, dds::ResultMsg result) {
    ready.emplace_back(run_id, std::move(result));
    ++done;
    if (!closed && ready.size() == 1) dds_set_guardcondition(guard, true);
  }

  dds::ResultMsg Evaluate(const Job& job) const {
    dds::ResultMsg r;
    r.task_id = job.task_id;
    try {
      if (noop) {
        const auto start = Clock::now();
        r.fitness = std::accumulate(job.genome.begin(), job.genome.end(), 0.0);
        r.ok = std::isfinite(r.fitness);
        if (!r.ok) r.error = "the fitness is not a finite number";
        r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      } else {
        TaskResult t = job.evaluator->Evaluate(job.genome);
        r.ok = t.ok;
        r.fitness = t.fitness;
        r.error = std::move(t.error);
        r.seconds = t.seconds;
        r.metrics.assign(t.metrics.begin(), t.metrics.end());
      }
    } catch (const std::exception& e) {   // Evaluate does not throw; bad_alloc might
      r = dds::ResultMsg{};
      r.task_id = job.task_id;
      r.error = std::string("evaluation failed: ") + e.what();
    }
    if (wrong_fitness && r.ok) r.fitness += 1.0;
    if (fail_tasks) {
      r.ok = false;
      r.error = "--test-fail-tasks: this worker fails every task";
    }
    return r;
  }

  static void Thread(std::shared_ptr<Shared> self) {
    std::unique_lock lock(self->mutex);
    for (;;) {
      self->work.wait(lock, [&] { return self->stopping || !self->queues.empty(); });
      if (self->stopping) return;
      auto [run_id, job] = self->PopLocked();
      ++self->running;
      const std::uint64_t n = ++self->taken;
      lock.unlock();
      if (self->hang_after > 0 && n == static_cast<std::uint64_t>(self->hang_after)) {
        self->log->warn("--test-hang-after {}: this evaluation thread hangs on task {} of run {}", n,
                        job.task_id, run_id);
        for (;;) std::this_thread::sleep_for(1h);
      }
      dds::ResultMsg result = self->Evaluate(job);
      lock.lock();
      --self->running;
      self->PushLocked(run_id, std::move(result));
      self->idle.notify_all();
    }
  }
};

// --- The service -------------------------------------------------------------------------

WorkerService::WorkerService(WorkerOptions options, std::shared_ptr<spdlog::logger> log)
    : options_(std::move(options)), log_(std::move(log)) {
  if (!log_) log_ = std::make_shared<spdlog::logger>("cgnp-worker", std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  if (options_.threads < 1) throw InputError("--threads: must be at least 1");
  if (options_.domain < 0 || options_.domain > 232) throw InputError("--domain: must be 0..232");
  if (options_.worker_id.empty()) options_.worker_id = DefaultWorkerId();
  if (!dds::ValidWorkerId(options_.worker_id))
    throw InputError("--worker-id '" + options_.worker_id + "': must not contain * ? [ ] or \\ (partition wildcards)");
  host_ = HostName();
  fingerprint_ = options_.test_fingerprint.empty() ? kBuildFingerprint : options_.test_fingerprint;
  protocol_version_ = cgnp_PROTOCOL_VERSION;

  dds_config_ = dds::SelectDdsConfig(options_.dds_config);
  log_->info("{}", dds_config_);
  log_->info("worker {} on {} (pid {}), domain {}, {} threads, capacity {} tasks per run", options_.worker_id,
             host_, ::getpid(), options_.domain, options_.threads, capacity());
  log_->info("build {}, protocol {}", fingerprint_, protocol_version_);

  using dds::TopicKind;
  participant_ = dds::CreateParticipant(options_.domain);
  const dds_entity_t p = participant_.get();
  definition_topic_ = dds::CreateTopic(p, TopicKind::kRunDefinition);
  task_topic_ = dds::CreateTopic(p, TopicKind::kTasks);
  result_topic_ = dds::CreateTopic(p, TopicKind::kResults);
  status_topic_ = dds::CreateTopic(p, TopicKind::kWorkerStatus);
  // The filter must be in place before the reader exists; options_ outlives the topic.
  dds::Check(dds_set_topic_filter_and_arg(task_topic_.get(), ForThisWorker, &options_.worker_id),
             "setting the task filter");
  definition_reader_ = dds::CreateReader(p, definition_topic_.get(), TopicKind::kRunDefinition);
  task_reader_ = dds::CreateReader(p, task_topic_.get(), TopicKind::kTasks, dds::TaskPartition(options_.worker_id));
  result_writer_ = dds::CreateWriter(p, result_topic_.get(), TopicKind::kResults);
  status_writer_ = dds::CreateWriter(p, status_topic_.get(), TopicKind::kWorkerStatus);

  definition_condition_ = dds::Entity(dds::Check(dds_create_readcondition(definition_reader_.get(), DDS_ANY_STATE),
                                                 "creating a read condition"));
  task_condition_ = dds::Entity(dds::Check(dds_create_readcondition(task_reader_.get(), DDS_ANY_STATE),
                                           "creating a read condition"));
  guard_ = dds::Entity(dds::Check(dds_create_guardcondition(p), "creating a guard condition"));
  waitset_ = dds::Entity(dds::Check(dds_create_waitset(p), "creating a waitset"));
  // Wakes up when a results reader matches, so held results go out at once.
  dds::Check(dds_set_status_mask(result_writer_.get(), DDS_PUBLICATION_MATCHED_STATUS), "setting a status mask");
  for (dds_entity_t e : {definition_condition_.get(), task_condition_.get(), guard_.get(), result_writer_.get()})
    dds::Check(dds_waitset_attach(waitset_.get(), e, e), "attaching to the waitset");

  stop_guard_ = guard_.get();
  shared_ = std::make_shared<Shared>();
  shared_->guard = guard_.get();
  shared_->hang_after = options_.test_hang_after;
  shared_->noop = options_.test_noop_evaluation;
  shared_->wrong_fitness = options_.test_wrong_fitness;
  shared_->fail_tasks = options_.test_fail_tasks;
  shared_->log = log_;
  if (options_.test_crash_after > 0) log_->warn("--test-crash-after {}: will kill itself", options_.test_crash_after);
  if (options_.test_hang_after > 0) log_->warn("--test-hang-after {}: one evaluation will hang", options_.test_hang_after);
  if (options_.test_noop_evaluation) log_->warn("--test-noop-evaluation: no simulation, fitness = sum of the genome");
  if (options_.test_wrong_fitness) log_->warn("--test-wrong-fitness: every fitness is off by +1");
  for (int i = 0; i < options_.threads; ++i) threads_.emplace_back(Shared::Thread, shared_);
}

WorkerService::~WorkerService() {
  try {
    Shutdown();
  } catch (const std::exception& e) {
    log_->error("stopping: {}", e.what());
  }
  for (std::thread& t : threads_)
    if (t.joinable()) t.detach();
}

void WorkerService::Stop() {
  stop_ = true;
  // A guard deleted meanwhile only makes this call fail.
  if (const dds_entity_t guard = stop_guard_.load(); guard > 0) dds_set_guardcondition(guard, true);
}

void WorkerService::Run() {
  if (!stop_) {
    MaybeWriteStatus(Clock::now(), true);
    log_->info("serving");
  }
  dds_attach_t triggered[8];
  while (!stop_) {
    Clock::time_point now = Clock::now();
    const dds_return_t rc = dds_waitset_wait(waitset_.get(), triggered, 8, ToDds(NextWakeUp(now) - now));
    if (rc < 0) throw std::runtime_error(std::string("waiting for DDS: ") + dds_strretcode(rc));
    if (stop_) break;
    bool ignored = false;
    dds_take_guardcondition(guard_.get(), &ignored);
    dds_publication_matched_status_t matched;
    dds_get_publication_matched_status(result_writer_.get(), &matched);   // resets the trigger
    HandleRunDefinitions();
    now = Clock::now();
    ResolvePending(now);
    HandleTasks();
    now = Clock::now();
    FlushResults(now);
    MaybeWriteStatus(now, false);
  }
  log_->info("stopping");
  Shutdown();
}

void WorkerService::HandleRunDefinitions() {
  for (dds::RunDefinitionMsg& msg : dds::TakeRunDefinitions(definition_reader_.get())) {
    if (!msg.alive) {
      const auto it = runs_.find(msg.run_id);
      if (it == runs_.end()) continue;
      runs_.erase(it);
      int dropped = 0;
      {
        std::lock_guard lock(shared_->mutex);
        if (auto q = shared_->queues.find(msg.run_id); q != shared_->queues.end()) {
          dropped = static_cast<int>(q->second.size());
          shared_->queued -= dropped;
          shared_->queues.erase(q);
        }
      }
      log_->info("run {} ended (its definition was disposed or its coordinator left); {} queued tasks dropped",
                 msg.run_id, dropped);
      continue;
    }
    if (msg.definition.empty() && msg.build_fingerprint.empty()) continue;   // a state change without data
    if (const auto it = runs_.find(msg.run_id); it != runs_.end() && it->second.content_hash == msg.content_hash)
      continue;   // the same definition again
    RunEntry entry;
    entry.content_hash = msg.content_hash;
    const std::string what = "run " + msg.run_id + " (definition " + Hex64(msg.content_hash) + ")";
    if (msg.build_fingerprint != fingerprint_) {
      entry.error = what + " needs build '" + msg.build_fingerprint + "'; this worker is '" + fingerprint_ + "'";
    } else if (msg.protocol_version != protocol_version_) {
      entry.error = what + " needs protocol " + std::to_string(msg.protocol_version) + "; this worker speaks " +
                    std::to_string(protocol_version_);
    } else {
      pb::RunDefinition definition;
      if (!definition.ParseFromString(msg.definition)) {
        entry.error = what + ": the definition does not parse";
      } else if (!definition.run_id().empty() && definition.run_id() != msg.run_id) {
        entry.error = what + ": the definition names run '" + definition.run_id() + "'";
      } else {
        try {
          entry.evaluator = std::make_shared<const RunEvaluator>(definition);
          if (definition.genome_length() != 0 && definition.genome_length() != entry.evaluator->genome_length())
            entry.error = what + ": genome_length " + std::to_string(definition.genome_length()) +
                          ", but the network has " + std::to_string(entry.evaluator->genome_length()) + " genes";
        } catch (const std::exception& e) {
          entry.error = what + ": " + e.what();
        }
        if (!entry.error.empty()) entry.evaluator.reset();
        else
          log_->info("learned {} '{}': {} genes", what, definition.name(), entry.evaluator->genome_length());
      }
    }
    if (!entry.error.empty()) log_->warn("ignoring {}", entry.error);
    runs_[msg.run_id] = std::move(entry);
  }
}

void WorkerService::HandleTasks() {
  const Clock::time_point now = Clock::now();
  for (dds::TaskBatchMsg& batch : dds::TakeTaskBatches(task_reader_.get())) {
    if (batch.worker_id != options_.worker_id) continue;   // the filter keeps these out already
    if (options_.test_crash_after > 0) {
      const auto limit = static_cast<std::uint64_t>(options_.test_crash_after);
      if (tasks_received_ < limit && tasks_received_ + batch.tasks.size() >= limit) {
        log_->warn("--test-crash-after {}: task {} arrived; killing myself", limit,
                   batch.tasks[limit - tasks_received_ - 1].task_id);
        log_->flush();
        std::raise(SIGKILL);
      }
    }
    tasks_received_ += batch.tasks.size();
    if (batch.tasks.empty()) continue;
    if (!Dispatch(batch, false)) {
      pending_tasks_ += static_cast<int>(batch.tasks.size());
      pending_.push_back(Pending{std::move(batch), now + kDefinitionWait});
    }
  }
}

void WorkerService::ResolvePending(Clock::time_point now) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (Dispatch(it->batch, now >= it->deadline)) {
      pending_tasks_ -= static_cast<int>(it->batch.tasks.size());
      it = pending_.erase(it);
    } else {
      ++it;
    }
  }
}

bool WorkerService::Dispatch(const dds::TaskBatchMsg& batch, bool waited_enough) {
  const auto it = runs_.find(batch.run_id);
  if (it == runs_.end() || it->second.content_hash != batch.content_hash) {
    if (!waited_enough) return false;
    const std::string error = it == runs_.end() ? "unknown run " + batch.run_id
                                                : "run definition " + Hex64(batch.content_hash) + " not known";
    log_->warn("{} tasks of run {}: {}", batch.tasks.size(), batch.run_id, error);
    ErrorResults(batch, error);
    return true;
  }
  if (!it->second.evaluator) {
    ErrorResults(batch, it->second.error);
    return true;
  }
  {
    std::lock_guard lock(shared_->mutex);
    std::deque<Shared::Job>& queue = shared_->queues[batch.run_id];
    for (const dds::TaskMsg& task : batch.tasks) queue.push_back(Shared::Job{task.task_id, task.genome, it->second.evaluator});
    shared_->queued += static_cast<int>(batch.tasks.size());
  }
  shared_->work.notify_all();
  return true;
}

void WorkerService::ErrorResults(const dds::TaskBatchMsg& batch, const std::string& error) {
  std::lock_guard lock(shared_->mutex);
  for (const dds::TaskMsg& task : batch.tasks) {
    dds::ResultMsg r;
    r.task_id = task.task_id;
    r.error = error;
    shared_->PushLocked(batch.run_id, std::move(r));
  }
}

void WorkerService::FlushResults(Clock::time_point now) {
  {
    std::lock_guard lock(shared_->mutex);
    if (unsent_.empty()) {
      unsent_.swap(shared_->ready);
    } else {
      std::move(shared_->ready.begin(), shared_->ready.end(), std::back_inserter(unsent_));
      shared_->ready.clear();
    }
  }
  if (unsent_.empty()) return;
  // Results are volatile: written before a results reader matched, they would be lost.
  dds_publication_matched_status_t matched{};
  dds_get_publication_matched_status(result_writer_.get(), &matched);
  if (matched.current_count == 0) {
    if (unsent_since_ == Clock::time_point{}) {
      unsent_since_ = now;
      log_->warn("no results reader yet: holding {} results", unsent_.size());
    } else if (now - unsent_since_ > kUnsentLimit) {
      log_->error("no results reader for {} s: dropping {} results",
                  std::chrono::duration_cast<std::chrono::seconds>(kUnsentLimit).count(), unsent_.size());
      unsent_.clear();
      unsent_since_ = {};
    }
    return;
  }
  unsent_since_ = {};
  // One batch per run, results in the order they finished.
  std::map<std::string, dds::ResultBatchMsg> batches;
  auto write = [&](dds::ResultBatchMsg& batch) {
    try {
      dds::Write(result_writer_.get(), batch);
    } catch (const std::exception& e) {
      log_->error("sending {} results of run {}: {}", batch.results.size(), batch.run_id, e.what());
    }
    batch.results.clear();
  };
  for (auto& [run_id, result] : unsent_) {
    dds::ResultBatchMsg& batch = batches[run_id];
    if (batch.run_id.empty()) {
      batch.run_id = run_id;
      batch.worker_id = options_.worker_id;
    }
    batch.results.push_back(std::move(result));
    if (batch.results.size() >= kMaxResultsPerSample) write(batch);
  }
  unsent_.clear();
  for (auto& [run_id, batch] : batches)
    if (!batch.results.empty()) write(batch);
}

int WorkerService::InHand() const {
  std::lock_guard lock(shared_->mutex);
  return pending_tasks_ + shared_->queued + shared_->running;
}

void WorkerService::MaybeWriteStatus(Clock::time_point now, bool force) {
  const int in_hand = InHand();
  const bool significant = !status_written_ || (in_hand == 0) != (last_status_.in_hand == 0) ||
                           std::abs(in_hand - last_status_.in_hand) >= std::max(1, capacity() / 4);
  const auto since = now - last_status_time_;
  if (!force && since < kStatusHeartbeat && !(significant && since >= kStatusMinInterval)) return;
  dds::WorkerStatusMsg status;
  status.worker_id = options_.worker_id;
  status.host = host_;
  status.pid = static_cast<int>(::getpid());
  status.threads = options_.threads;
  status.capacity = capacity();
  status.in_hand = in_hand;
  {
    std::lock_guard lock(shared_->mutex);
    status.tasks_done = shared_->done;
  }
  status.build_fingerprint = fingerprint_;
  status.protocol_version = protocol_version_;
  try {
    dds::Write(status_writer_.get(), status);
  } catch (const std::exception& e) {
    log_->error("writing the worker status: {}", e.what());
  }
  last_status_ = status;
  last_status_time_ = now;
  status_written_ = true;
}

Clock::time_point WorkerService::NextWakeUp(Clock::time_point now) const {
  Clock::time_point wake = last_status_time_ + kStatusHeartbeat;
  const int in_hand = InHand();
  if ((in_hand == 0) != (last_status_.in_hand == 0) ||
      std::abs(in_hand - last_status_.in_hand) >= std::max(1, capacity() / 4))
    wake = std::min(wake, last_status_time_ + kStatusMinInterval);
  for (const Pending& p : pending_) wake = std::min(wake, p.deadline);
  if (!unsent_.empty()) wake = std::min(wake, unsent_since_ + kUnsentLimit + 1ms);
  return std::max(wake, now);
}

void WorkerService::Shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  int dropped = 0;
  {
    std::lock_guard lock(shared_->mutex);
    shared_->stopping = true;
    dropped = shared_->queued;
    shared_->queues.clear();
    shared_->queued = 0;
  }
  shared_->work.notify_all();
  bool finished = false;
  {
    std::unique_lock lock(shared_->mutex);
    if (shared_->running > 0)
      log_->info("stopping: {} queued and {} waiting tasks dropped; waiting up to {} ms for {} running", dropped,
                 pending_tasks_, std::chrono::duration_cast<std::chrono::milliseconds>(kStopGrace).count(),
                 shared_->running);
    finished = shared_->idle.wait_for(lock, kStopGrace, [&] { return shared_->running == 0; });
  }
  FlushResults(Clock::now());
  {
    std::lock_guard lock(shared_->mutex);
    shared_->closed = true;   // no thread touches the guard condition from here on
  }
  if (status_written_) {
    try {
      dds::Dispose(status_writer_.get(), last_status_);
    } catch (const std::exception& e) {
      log_->error("disposing the worker status: {}", e.what());
    }
  }
  // Let the dispose and the last results reach their readers before the writers go.
  dds_wait_for_acks(status_writer_.get(), DDS_SECS(1));
  dds_wait_for_acks(result_writer_.get(), DDS_SECS(1));
  if (finished) {
    for (std::thread& t : threads_) t.join();
  } else {
    log_->warn("abandoning {} evaluation(s) still running", shared_->running);
    for (std::thread& t : threads_) t.detach();
    abandoned_ = true;
  }
  threads_.clear();
  stop_guard_ = 0;
  waitset_.Reset();
  guard_.Reset();
  task_condition_.Reset();
  definition_condition_.Reset();
  status_writer_.Reset();
  result_writer_.Reset();
  task_reader_.Reset();
  definition_reader_.Reset();
  status_topic_.Reset();
  result_topic_.Reset();
  task_topic_.Reset();
  definition_topic_.Reset();
  participant_.Reset();
  log_->info("stopped: {} tasks done", shared_->done);
}

}  // namespace cgnp
