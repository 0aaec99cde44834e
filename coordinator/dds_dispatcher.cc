#include "dds_dispatcher.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <spdlog/spdlog.h>

#include "cgnp.h"
#include "dds/topics.h"
#include "util/build_info.h"
#include "util/hash.h"

namespace cgnp {
namespace {

constexpr auto kPoll = std::chrono::milliseconds(100);

std::string GuidText(const dds_guid_t& guid) {
  return std::string(reinterpret_cast<const char*>(guid.v), sizeof guid.v);
}

// The GUID of the participant of the writer behind `publication` (as `reader` matched it).
std::string ParticipantOf(dds_entity_t reader, dds_instance_handle_t publication) {
  dds_builtintopic_endpoint_t* endpoint = dds_get_matched_publication_data(reader, publication);
  if (!endpoint) return "";
  const std::string key = GuidText(endpoint->participant_key);
  dds_builtintopic_free_endpoint(endpoint);
  return key;
}

std::string NewRunId(const std::string& name) {
  std::random_device device;
  const std::uint64_t nonce = (static_cast<std::uint64_t>(device()) << 32) ^ device();
  return name + "-" + Hex64(nonce).substr(0, 8);
}

}  // namespace

DdsDispatcher::DdsDispatcher(dds_entity_t participant, const pb::RunDefinition& definition,
                             const pb::DispatchSettings& settings, const std::atomic<bool>* interrupted)
    : participant_(participant), definition_(definition), settings_(settings), interrupted_(interrupted) {
  using dds::TopicKind;
  run_id_ = NewRunId(definition.name());
  definition_.set_run_id(run_id_);
  content_hash_ = Fnv1a64(definition_.SerializeAsString());
  run_topic_ = dds::CreateTopic(participant, TopicKind::kRunDefinition);
  task_topic_ = dds::CreateTopic(participant, TopicKind::kTasks);
  result_topic_ = dds::CreateTopic(participant, TopicKind::kResults);
  status_topic_ = dds::CreateTopic(participant, TopicKind::kWorkerStatus);
  run_writer_ = dds::CreateWriter(participant, run_topic_.get(), TopicKind::kRunDefinition);
  result_reader_ = dds::CreateReader(participant, result_topic_.get(), TopicKind::kResults);
  status_reader_ = dds::CreateReader(participant, status_topic_.get(), TopicKind::kWorkerStatus);
  waitset_ = dds::Entity(dds::Check(dds_create_waitset(participant), "creating a waitset"));
  result_condition_ = dds::Entity(dds::Check(dds_create_readcondition(result_reader_.get(), DDS_ANY_STATE), "condition"));
  status_condition_ = dds::Entity(dds::Check(dds_create_readcondition(status_reader_.get(), DDS_ANY_STATE), "condition"));
  dds::Check(dds_waitset_attach(waitset_.get(), result_condition_.get(), 0), "attaching");
  dds::Check(dds_waitset_attach(waitset_.get(), status_condition_.get(), 0), "attaching");
  PublishRunDefinition();
  spdlog::info("run {} published (definition {}, fingerprint \"{}\")", run_id_, Hex64(content_hash_), kBuildFingerprint);
}

DdsDispatcher::~DdsDispatcher() {
  try {
    dds::RunDefinitionMsg msg;
    msg.run_id = run_id_;
    dds::Dispose(run_writer_.get(), msg);   // workers drop the run
  } catch (const std::exception& e) {
    spdlog::warn("withdrawing run {}: {}", run_id_, e.what());
  }
}

void DdsDispatcher::PublishRunDefinition() {
  dds::RunDefinitionMsg msg;
  msg.run_id = run_id_;
  msg.content_hash = content_hash_;
  msg.build_fingerprint = kBuildFingerprint;
  msg.protocol_version = cgnp_PROTOCOL_VERSION;
  msg.definition = definition_.SerializeAsString();
  dds::Write(run_writer_.get(), msg);
}

int DdsDispatcher::workers_alive() const {
  int n = 0;
  for (const auto& [id, w] : workers_) n += Eligible(w);
  return n;
}

void DdsDispatcher::Quarantine(const std::string& worker) {
  Worker& w = workers_[worker];
  if (w.quarantined) return;
  w.quarantined = true;
  quarantined_.push_back(worker);
  spdlog::warn("worker {} quarantined: it gets no more tasks and its results are dropped", worker);
  RequeueAll(w, "worker quarantined");
}

bool DdsDispatcher::SomeWorkerForPending() const {
  for (size_t i : pending_)
    for (const auto& [id, w] : workers_)
      if (Eligible(w) && MayTake(id, i)) return true;
  return false;
}

void DdsDispatcher::ReadStatus() {
  for (const dds::WorkerStatusMsg& s : dds::TakeWorkerStatus(status_reader_.get())) {
    Worker& w = workers_[s.worker_id];
    const bool was_alive = w.alive;
    w.alive = s.alive;
    if (s.alive && !s.build_fingerprint.empty()) {
      if (w.participant.empty() || s.publication_handle != w.status.publication_handle) {
        // A first status, or a worker restarted under the same id: a new participant.
        const std::string participant = ParticipantOf(status_reader_.get(), s.publication_handle);
        if (participant != w.participant) w.matched = false;
        w.participant = participant;
      }
      w.status = s;
      w.usable = s.build_fingerprint == kBuildFingerprint && s.protocol_version == cgnp_PROTOCOL_VERSION &&
                 s.capacity > 0;
      if (!w.usable && ignored_.insert(s.worker_id).second)
        spdlog::warn("ignoring worker {}: {}", s.worker_id,
                     s.protocol_version != cgnp_PROTOCOL_VERSION
                         ? "protocol " + std::to_string(s.protocol_version) + ", not " + std::to_string(cgnp_PROTOCOL_VERSION)
                         : "build \"" + s.build_fingerprint + "\" differs from \"" + kBuildFingerprint + "\"");
      if (!was_alive && w.usable) spdlog::info("worker {} joined ({} threads, capacity {})", s.worker_id, s.threads, s.capacity);
    }
    if (was_alive && !w.alive) {
      w.matched = false;   // its reader is gone with it; matched again when it is back
      spdlog::warn("worker {} is gone; its {} tasks go to others", s.worker_id, w.in_flight.size());
      RequeueAll(w, "worker gone");
    }
  }
}

void DdsDispatcher::RequeueAll(Worker& w, const char* why) {
  const std::set<std::uint64_t> held = std::move(w.in_flight);
  w.in_flight.clear();
  for (std::uint64_t task_id : held) Requeue(task_id, why);
}

void DdsDispatcher::Requeue(std::uint64_t task_id, const char* why) {
  const auto found = index_of_.find(task_id);
  if (found == index_of_.end()) return;   // of an earlier call: nothing waits for it
  TaskState& t = state_[found->second];
  if (t.done || t.worker.empty()) return;
  spdlog::debug("task {} back in the queue: {}", task_id, why);
  t.worker.clear();
  pending_.insert(found->second);
  ++reassignments_;
}

void DdsDispatcher::Accept(const dds::ResultMsg& r, const std::string& worker, std::vector<TaskResult>& results,
                           size_t& done) {
  auto w = workers_.find(worker);
  if (w != workers_.end()) w->second.in_flight.erase(r.task_id);   // its slot is free again
  if (r.ok && !std::isfinite(r.fitness)) {
    ++malformed_;
    return;   // as if never received: the deadline sends the task elsewhere
  }
  const auto found = index_of_.find(r.task_id);
  if (found == index_of_.end()) {
    ++unknown_task_;
    return;
  }
  const size_t i = found->second;
  TaskState& t = state_[i];
  if (t.done) {
    ++duplicates_;
    return;
  }
  if (!t.sent_to.count(worker)) {
    ++unsolicited_;
    return;
  }
  slowest_evaluation_s_ = std::max(slowest_evaluation_s_, r.seconds);
  mean_evaluation_s_ = mean_evaluation_s_ == 0 ? r.seconds : 0.95 * mean_evaluation_s_ + 0.05 * r.seconds;
  if (!r.ok) {
    ++failed_results_;
    ++t.failures;
    t.failed_on.insert(worker);
    spdlog::warn("task {} failed on {} ({} of {}): {}", r.task_id, worker, t.failures, settings_.max_task_failures(),
                 r.error);
    if (t.failures >= settings_.max_task_failures())
      throw RunFailure("task " + std::to_string(r.task_id) + " failed " + std::to_string(t.failures) +
                       " times; last: " + r.error);
    if (t.worker == worker) {
      t.worker.clear();
      pending_.insert(i);
    }
    return;
  }
  t.done = true;
  t.worker.clear();
  pending_.erase(i);
  TaskResult& out = results[i];
  out.ok = true;
  out.fitness = r.fitness;
  out.seconds = r.seconds;
  out.worker = worker;
  for (const auto& [name, value] : r.metrics) out.metrics[name] = value;
  ++done;
}

bool DdsDispatcher::FromItsParticipant(const dds::ResultBatchMsg& batch) {
  const auto w = workers_.find(batch.worker_id);
  if (w == workers_.end() || w->second.participant.empty()) return true;
  auto known = participant_of_.find(batch.publication_handle);
  if (known == participant_of_.end() || known->second.empty())
    known = participant_of_.insert_or_assign(batch.publication_handle,
                                             ParticipantOf(result_reader_.get(), batch.publication_handle)).first;
  return known->second == w->second.participant;
}

void DdsDispatcher::ReadResults(std::vector<TaskResult>& results, size_t& done) {
  for (const dds::ResultBatchMsg& batch : dds::TakeResultBatches(result_reader_.get())) {
    if (batch.run_id != run_id_) {
      foreign_run_ += batch.results.size();
      continue;
    }
    if (const auto w = workers_.find(batch.worker_id); w != workers_.end() && w->second.quarantined) {
      quarantined_results_ += batch.results.size();
      continue;
    }
    if (!FromItsParticipant(batch)) {
      impostor_ += batch.results.size();
      continue;
    }
    for (const dds::ResultMsg& r : batch.results) Accept(r, batch.worker_id, results, done);
  }
}

int DdsDispatcher::Window(const Worker& w) const {
  constexpr double kWorkPerThread = 0.02;   // seconds of work queued per thread
  const int threads = std::max(1, w.status.threads);
  int window = 2 * threads;
  if (mean_evaluation_s_ > 0)
    window = std::max(window, static_cast<int>(threads * std::ceil(kWorkPerThread / mean_evaluation_s_)));
  return std::min(window, w.status.capacity);
}

double DdsDispatcher::Deadline() const {
  if (settings_.task_timeout_s() > 0) return settings_.task_timeout_s();
  return std::max(settings_.reassign_bound_s(), 4 * slowest_evaluation_s_);
}

void DdsDispatcher::CheckDeadlines() {
  const auto now = Clock::now();
  const double deadline = Deadline();
  for (const auto& [id, w] : workers_)
    for (std::uint64_t task_id : w.in_flight) {
      const auto found = index_of_.find(task_id);
      if (found == index_of_.end()) continue;
      TaskState& t = state_[found->second];
      if (t.done || t.worker != id) continue;   // already given to another
      if (std::chrono::duration<double>(now - t.assigned).count() <= deadline) continue;
      spdlog::warn("task {} held by {} for more than {:.1f} s; giving it to another worker", task_id, id, deadline);
      // The slow worker keeps the slot until it answers: it gets no more work meanwhile.
      t.worker.clear();
      pending_.insert(found->second);
      ++reassignments_;
    }
}

bool DdsDispatcher::ReaderMatched(const std::string& id, Worker& w) {
  if (w.matched) return true;
  if (!w.task_writer)
    w.task_writer = dds::CreateWriter(participant_, task_topic_.get(), dds::TopicKind::kTasks, dds::TaskPartition(id));
  dds_instance_handle_t handles[16];
  const dds_return_t n = dds_get_matched_subscriptions(w.task_writer.get(), handles, 16);
  for (dds_return_t i = 0; i < n && i < 16 && !w.matched; ++i) {
    dds_builtintopic_endpoint_t* endpoint = dds_get_matched_subscription_data(w.task_writer.get(), handles[i]);
    if (!endpoint) continue;
    w.matched = GuidText(endpoint->participant_key) == w.participant;
    dds_builtintopic_free_endpoint(endpoint);
  }
  return w.matched;
}

void DdsDispatcher::Dispatch() {
  if (pending_.empty()) return;
  auto ready = [this](const std::string& id, Worker& w) {
    return Eligible(w) && !w.participant.empty() && ReaderMatched(id, w);   // cached once matched
  };
  size_t ready_workers = 0;
  for (auto& [id, w] : workers_) ready_workers += ready(id, w);
  if (ready_workers == 0) return;
  bool sent = true;
  while (sent && !pending_.empty()) {
    sent = false;
    // A pass gives each worker at most its share of what is left, so that a small
    // generation is spread over every worker rather than queued at the first.
    const size_t share = (pending_.size() + ready_workers - 1) / ready_workers;
    for (auto& [id, w] : workers_) {
      if (!ready(id, w) || pending_.empty()) continue;
      const int free = Window(w) - static_cast<int>(w.in_flight.size());
      if (free <= 0) continue;
      dds::TaskBatchMsg batch{id, run_id_, content_hash_, {}};
      const size_t limit = std::min({static_cast<size_t>(free), static_cast<size_t>(settings_.batch_size()), share});
      // Prefer tasks that did not already fail on this worker.
      for (auto it = pending_.begin(); it != pending_.end() && batch.tasks.size() < limit;) {
        const size_t i = *it;
        if (!MayTake(id, i) || (state_[i].failed_on.count(id) && state_[i].failed_on.size() < workers_.size())) {
          ++it;
          continue;
        }
        batch.tasks.push_back(dds::TaskMsg{(*tasks_)[i].task_id, (*tasks_)[i].genome});
        state_[i].worker = id;
        state_[i].sent_to.insert(id);
        state_[i].assigned = Clock::now();
        w.in_flight.insert((*tasks_)[i].task_id);
        it = pending_.erase(it);
      }
      if (batch.tasks.empty()) continue;
      dds::Write(w.task_writer.get(), batch);
      seen_.insert(id);
      tasks_sent_ += batch.tasks.size();
      ++batches_sent_;
      sent = true;
    }
  }
}

void DdsDispatcher::WaitForWork(Clock::time_point& waiting_since) {
  if (pending_.empty() || SomeWorkerForPending()) {
    waiting_since = Clock::now();
    waiting_said_ = -5;
  } else {
    const double waited = std::chrono::duration<double>(Clock::now() - waiting_since).count();
    if (waited > settings_.no_worker_timeout_s())
      throw RunFailure("no matching worker on the domain for " + std::to_string(static_cast<int>(waited)) + " s");
    if (static_cast<int>(waited) >= waiting_said_ + 5) {
      waiting_said_ = static_cast<int>(waited);
      spdlog::info("waiting for workers: {} tasks queued, no matching worker that may take them (giving up after {} s)",
                   pending_.size(), settings_.no_worker_timeout_s());
    }
  }
  dds_waitset_wait(waitset_.get(), nullptr, 0, std::chrono::duration_cast<std::chrono::nanoseconds>(kPoll).count());
}

std::vector<TaskResult> DdsDispatcher::EvaluateAll(const std::vector<EvaluationTask>& tasks) {
  tasks_ = &tasks;
  index_of_.clear();
  state_.assign(tasks.size(), TaskState{});
  pending_.clear();
  for (size_t i = 0; i < tasks.size(); ++i) {
    index_of_[tasks[i].task_id] = i;
    pending_.insert(i);
  }
  std::vector<TaskResult> results(tasks.size());
  size_t done = 0;
  auto waiting_since = Clock::now();
  while (done < tasks.size()) {
    if (interrupted_ && *interrupted_) throw Interrupted();
    ReadStatus();
    ReadResults(results, done);
    if (done == tasks.size()) break;
    CheckDeadlines();
    Dispatch();
    WaitForWork(waiting_since);
  }
  tasks_ = nullptr;
  return results;
}

nlohmann::json DdsDispatcher::Counters() const {
  return {{"tasks_sent", tasks_sent_},          {"batches_sent", batches_sent_},
          {"reassignments", reassignments_},    {"duplicate_results", duplicates_},
          {"foreign_run_results", foreign_run_}, {"unknown_task_results", unknown_task_},
          {"malformed_results", malformed_},    {"failed_results", failed_results_},
          {"ignored_workers", ignored_.size()}, {"quarantined_workers", quarantined_.size()},
          {"quarantined_results", quarantined_results_}, {"unsolicited_results", unsolicited_},
          {"impostor_results", impostor_}};
}

}  // namespace cgnp
