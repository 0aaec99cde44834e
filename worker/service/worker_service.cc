#include "service/worker_service.h"

#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <condition_variable>
#include <random>
#include <stdexcept>
#include <utility>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "cgnp.h"
#include "dds/dds_config.h"
#include "dds/sample_limits.h"
#include "dds/topics.h"
#include "dds/writer_identity.h"
#include "service/task_queue.h"
#include "util/build_info.h"
#include "util/input_error.h"

namespace cgnp {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

namespace {

// How long a task waits for its run's definition, which travels on another topic.
constexpr auto kDefinitionWait = 5s;
// How long running evaluations may finish once the service stops.
constexpr auto kStopGrace = 1s;
// How often runs whose publisher went without a dispose are looked for.
constexpr auto kGoneCheck = 500ms;
// Tasks waiting for their run's definition, in capacities: beyond it, batches are dropped
// unanswered (the coordinator's deadline moves them), so no sender can fill the memory.
constexpr int kPendingCapacities = 4;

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
  std::mutex mutex;
  std::condition_variable work;   // a task was queued, or the service stops
  std::condition_variable idle;   // an evaluation finished
  TaskQueue queue;
  int running = 0;
  std::size_t running_bytes = 0;  // genome bytes of the running tasks
  std::uint64_t taken = 0;        // tasks taken by evaluation threads, ever
  std::uint64_t done = 0;         // results produced (errors included)
  bool stopping = false;          // threads take no more tasks
  bool closed = false;            // the guard condition may be gone
  ResultOutbox::Ready ready;      // (run_id, result) for the main thread
  dds_entity_t guard = 0;
  std::shared_ptr<const TaskEvaluator> evaluator;

  // Under `mutex`: hands a result to the main thread.
  void PushLocked(const std::string& run_id, dds::ResultMsg result) {
    ready.emplace_back(run_id, std::move(result));
    ++done;
    if (!closed && ready.size() == 1) dds_set_guardcondition(guard, true);
  }

  dds::ResultMsg Evaluate(const std::string& run_id, const TaskQueue::Job& job, std::uint64_t taken) const {
    TaskResult t = evaluator->Evaluate({run_id, job.task_id, job.genome, *job.evaluator, taken, job.block});
    dds::ResultMsg r;
    r.task_id = job.task_id;
    r.ok = t.ok;
    r.fitness = t.fitness;
    r.error = std::move(t.error);
    r.seconds = t.seconds;
    r.metrics.assign(t.metrics.begin(), t.metrics.end());
    r.block_records = std::move(t.block_records);
    return r;
  }

  static void Thread(std::shared_ptr<Shared> self) {
    std::unique_lock lock(self->mutex);
    for (;;) {
      self->work.wait(lock, [&] { return self->stopping || !self->queue.empty(); });
      if (self->stopping) return;
      auto [run_id, job] = self->queue.Pop();
      ++self->running;
      const std::size_t bytes = job.genome.size() * sizeof(double);
      self->running_bytes += bytes;
      const std::uint64_t taken = ++self->taken;   // numbered here, so the order is the take order
      lock.unlock();
      dds::ResultMsg result = self->Evaluate(run_id, job, taken);
      lock.lock();
      --self->running;
      self->running_bytes -= bytes;
      self->PushLocked(run_id, std::move(result));
      self->idle.notify_all();
    }
  }
};

// --- The service -------------------------------------------------------------------------

WorkerOptions WorkerService::Checked(WorkerOptions options) {
  if (options.threads < 1) throw InputError("--threads: must be at least 1");
  if (options.domain < 0 || options.domain > 232) throw InputError("--domain: must be 0..232");
  if (options.worker_id.empty()) options.worker_id = DefaultWorkerId();
  if (!dds::ValidWorkerId(options.worker_id))
    throw InputError("--worker-id '" + options.worker_id + "': must not contain * ? [ ] or \\ (partition wildcards)");
  if (options.fingerprint.empty()) options.fingerprint = kBuildFingerprint;
  return options;
}

WorkerService::WorkerService(WorkerOptions options, std::shared_ptr<spdlog::logger> log,
                             std::shared_ptr<TaskEvaluator> evaluator)
    : options_(Checked(std::move(options))),
      log_(log ? std::move(log)
               : std::make_shared<spdlog::logger>("cgnp-worker", std::make_shared<spdlog::sinks::stderr_color_sink_mt>())),
      host_(HostName()),
      protocol_version_(cgnp_WIRE_PROTOCOL_VERSION),
      evaluator_(evaluator ? std::move(evaluator) : std::make_shared<RunTaskEvaluator>()),
      runs_(options_.fingerprint, protocol_version_),
      outbox_(options_.worker_id),
      throttle_(capacity()) {
  dds_config_ = dds::SelectDdsConfig(options_.dds_config);
  log_->info("{}", dds_config_);
  log_->info("{}", dds::LimitSampleSize(dds::kMaxSampleBytes));
  log_->info("worker {} on {} (pid {}), domain {}, {} threads, capacity {} tasks per run", options_.worker_id,
             host_, ::getpid(), options_.domain, options_.threads, capacity());
  log_->info("build {} (commit {}), protocol {}", options_.fingerprint, kBuildCommit, protocol_version_);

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
  // Deep, so that another writer's samples of a run cannot displace its publisher's before
  // they are taken (RunRegistry then drops them).
  definition_reader_ = dds::CreateDeepReader(p, definition_topic_.get(), TopicKind::kRunDefinition, 16,
                                             dds::kReaderMaxSamples);
  task_reader_ = dds::CreateReader(p, task_topic_.get(), TopicKind::kTasks, dds::TaskPartition(options_.worker_id),
                                   dds::kReaderMaxSamples);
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
  shared_->evaluator = evaluator_;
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

void WorkerService::LogDrop(const std::string& kind, const std::string& text, Clock::time_point now) {
  if (drop_log_.Allow(kind, now)) log_->warn("{}{}", text, drop_log_.Suppressed(kind));
}

void WorkerService::Dropped(const std::string& kind, const std::string& text, Clock::time_point now) {
  ++drops_[kind];
  LogDrop(kind, text, now);
}

void WorkerService::HandleRunDefinitions() {
  const auto alive = [&](dds_instance_handle_t h) { return dds::WriterMatched(definition_reader_.get(), h); };
  const Clock::time_point now = Clock::now();
  for (const dds::RunDefinitionMsg& msg : dds::TakeRunDefinitions(definition_reader_.get())) {
    const std::string publisher = dds::WriterParticipant(definition_reader_.get(), msg.publication_handle);
    if (msg.alive && publisher.empty()) continue;   // its writer is gone already: nobody to serve
    const RunRegistry::Change change = runs_.Apply(msg, publisher, alive);
    switch (change.kind) {
      case RunRegistry::Change::kNone: break;
      case RunRegistry::Change::kLearned: log_->info("learned {}", change.text); break;
      case RunRegistry::Change::kRejected: LogDrop("rejected", "ignoring " + change.text, now); break;
      case RunRegistry::Change::kMismatch:
        Dropped("mismatch", change.text + " (" + std::to_string(runs_.mismatched_definitions()) + " so dropped)", now);
        break;
      case RunRegistry::Change::kFull: Dropped("too many runs", change.text, now); break;
      case RunRegistry::Change::kForeign:
        Dropped("foreign definition",
                change.text + " (" + std::to_string(runs_.foreign_definitions()) + " so dropped)", now);
        break;
      case RunRegistry::Change::kForgotten: Forget(msg.run_id, change); break;
    }
  }
  ForgetGoneRuns(now);
}

void WorkerService::Forget(const std::string& run_id, const RunRegistry::Change& change) {
  int dropped = 0;
  {
    std::lock_guard lock(shared_->mutex);
    dropped = shared_->queue.DropRun(run_id, change.forgotten.get());
  }
  log_->info("run {} ended (its definition was disposed or its coordinator left); {} queued tasks dropped", run_id,
             dropped);
}

void WorkerService::ForgetGoneRuns(Clock::time_point now) {
  if (now < next_gone_check_) return;
  next_gone_check_ = now + kGoneCheck;
  const auto alive = [&](dds_instance_handle_t h) { return dds::WriterMatched(definition_reader_.get(), h); };
  for (const auto& [run_id, change] : runs_.ForgetGone(alive)) Forget(run_id, change);
}

std::string WorkerService::TaskSender(dds_instance_handle_t publication) {
  auto known = task_senders_.find(publication);
  if (known == task_senders_.end() || known->second.empty())
    known = task_senders_.insert_or_assign(publication, dds::WriterParticipant(task_reader_.get(), publication)).first;
  return known->second;
}

std::size_t WorkerService::HeldGenomeBytes() const {
  std::lock_guard lock(shared_->mutex);
  return pending_bytes_ + shared_->queue.genome_bytes() + shared_->running_bytes;
}

namespace {

std::size_t GenomeBytes(const dds::TaskBatchMsg& batch) {
  std::size_t bytes = 0;
  for (const dds::TaskMsg& task : batch.tasks) bytes += task.genome.size() * sizeof(double);
  return bytes;
}

}  // namespace

bool WorkerService::Acceptable(const dds::TaskBatchMsg& batch, Clock::time_point now) {
  const int n = static_cast<int>(batch.tasks.size());
  const bool within_memory = HeldGenomeBytes() + GenomeBytes(batch) <= dds::kMaxHeldGenomeBytes;
  if (n <= capacity() && pending_tasks_ + n <= kPendingCapacities * capacity() && within_memory) return true;
  excess_tasks_ += batch.tasks.size();
  Dropped("excess", "dropped a batch of " + std::to_string(n) + " tasks of run " + batch.run_id + ": beyond " +
                        (within_memory ? "the capacity " + std::to_string(capacity())
                                       : "the " + std::to_string(dds::kMaxHeldGenomeBytes >> 20) +
                                             " MiB of genomes a worker holds") +
                        " (" + std::to_string(excess_tasks_) + " tasks so dropped)", now);
  return false;
}

void WorkerService::HandleTasks() {
  const Clock::time_point now = Clock::now();
  for (dds::TaskBatchMsg& batch : dds::TakeTaskBatches(task_reader_.get())) {
    if (batch.worker_id != options_.worker_id) continue;   // the filter keeps these out already
    for (const dds::TaskMsg& task : batch.tasks) evaluator_->Received(++tasks_received_, task.task_id);
    if (batch.tasks.empty() || !Acceptable(batch, now)) continue;
    std::string sender = TaskSender(batch.publication_handle);
    if (!Dispatch(batch, sender, false)) {
      pending_tasks_ += static_cast<int>(batch.tasks.size());
      pending_bytes_ += GenomeBytes(batch);
      pending_.push_back(Pending{std::move(batch), std::move(sender), now + kDefinitionWait});
    }
  }
}

void WorkerService::ResolvePending(Clock::time_point now) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->sender.empty()) it->sender = TaskSender(it->batch.publication_handle);
    if (Dispatch(it->batch, it->sender, now >= it->deadline)) {
      pending_tasks_ -= static_cast<int>(it->batch.tasks.size());
      pending_bytes_ -= GenomeBytes(it->batch);
      it = pending_.erase(it);
    } else {
      ++it;
    }
  }
}

bool WorkerService::Dispatch(const dds::TaskBatchMsg& batch, const std::string& sender, bool waited_enough) {
  const RunRegistry::Lookup run = runs_.Find(batch.run_id, batch.content_hash, sender);
  if (run.kind == RunRegistry::Lookup::kForeign) {
    // Answering would make the run's coordinator count an error of this worker's.
    foreign_tasks_ += batch.tasks.size();
    Dropped("foreign tasks", "dropped " + std::to_string(batch.tasks.size()) + " tasks: " + run.error +
                                 " (" + std::to_string(foreign_tasks_) + " tasks so dropped)", Clock::now());
    return true;
  }
  if (run.kind == RunRegistry::Lookup::kUnknown) {
    if (!waited_enough) return false;
    LogDrop("unknown run", std::to_string(batch.tasks.size()) + " tasks of run " + batch.run_id + ": " + run.error,
            Clock::now());
    ErrorResults(batch, run.error);
    return true;
  }
  if (run.kind == RunRegistry::Lookup::kRejected) {
    ErrorResults(batch, run.error);
    return true;
  }
  {
    std::lock_guard lock(shared_->mutex);
    for (const dds::TaskMsg& task : batch.tasks) {
      std::optional<ShotBlock> block;
      if (task.block_end != 0) block = ShotBlock{task.block_begin, task.block_end};
      shared_->queue.Push(batch.run_id, {task.task_id, task.genome, run.evaluator, block});
    }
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
    outbox_.Add(shared_->ready);
  }
  if (outbox_.empty()) return;
  dds_publication_matched_status_t matched{};
  dds_get_publication_matched_status(result_writer_.get(), &matched);
  if (matched.current_count == 0) {
    const ResultOutbox::Held held = outbox_.Hold(now);
    if (held.started) log_->warn("no results reader yet: holding {} results", held.count);
    if (held.dropped)
      log_->error("no results reader for {} s: dropping {} results",
                  std::chrono::duration_cast<std::chrono::seconds>(ResultOutbox::kHoldLimit).count(), held.count);
    return;
  }
  for (const dds::ResultBatchMsg& batch : outbox_.TakeBatches()) {
    try {
      dds::Write(result_writer_.get(), batch);
    } catch (const std::exception& e) {
      log_->error("sending {} results of run {}: {}", batch.results.size(), batch.run_id, e.what());
    }
  }
}

int WorkerService::InHand() const {
  std::lock_guard lock(shared_->mutex);
  return pending_tasks_ + shared_->queue.size() + shared_->running;
}

std::uint64_t WorkerService::SamplesDropped() const {
  std::uint64_t n = 0;
  for (const auto& [kind, count] : drops_) n += count;
  return n;
}

void WorkerService::MaybeWriteStatus(Clock::time_point now, bool force) {
  const int in_hand = InHand();
  const std::uint64_t dropped = SamplesDropped();
  if (!force && !throttle_.Due(in_hand, now, dropped)) return;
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
  status.build_fingerprint = options_.fingerprint;
  status.protocol_version = protocol_version_;
  status.samples_dropped = dropped;
  for (const auto& [kind, count] : drops_)
    status.drops += (status.drops.empty() ? "" : ", ") + kind + " " + std::to_string(count);
  try {
    dds::Write(status_writer_.get(), status);
  } catch (const std::exception& e) {
    log_->error("writing the worker status: {}", e.what());
  }
  last_status_ = status;
  throttle_.Written(in_hand, now, dropped);
}

Clock::time_point WorkerService::NextWakeUp(Clock::time_point now) const {
  Clock::time_point wake = throttle_.NextDue(InHand(), SamplesDropped());
  for (const Pending& p : pending_) wake = std::min(wake, p.deadline);
  if (!outbox_.empty()) wake = std::min(wake, outbox_.drop_time());
  return std::max(wake, now);
}

void WorkerService::Shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  int dropped = 0;
  {
    std::lock_guard lock(shared_->mutex);
    shared_->stopping = true;
    dropped = shared_->queue.Clear();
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
  if (throttle_.written()) {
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
