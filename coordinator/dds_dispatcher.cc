#include "dds_dispatcher.h"

#include <random>

#include <spdlog/spdlog.h>

#include "cgnp.h"
#include "dds/sample_limits.h"
#include "dds/topics.h"
#include "dds/writer_identity.h"
#include "util/build_info.h"
#include "util/hash.h"

namespace cgnp {
namespace {

constexpr auto kPoll = std::chrono::milliseconds(100);

// How often workers whose status writer went without a word are looked for: each look asks
// Cyclone about every live worker's writer.
constexpr auto kExpiryCheck = std::chrono::milliseconds(500);
// A run definition disposed or replaced by another writer is written again at most this often,
// so that a flood of disposes cannot make the coordinator flood the domain in turn.
constexpr auto kReassertInterval = std::chrono::milliseconds(100);

// Keeps only the run definition samples of this run (`arg`: its id), before they are stored.
bool ForThisRun(const void* sample, void* arg) {
  const auto* run = static_cast<const cgnp_RunDefinition*>(sample);
  return run->run_id != nullptr && *static_cast<const std::string*>(arg) == run->run_id;
}

std::string NewRunId(const std::string& name) {
  std::random_device device;
  const std::uint64_t nonce = (static_cast<std::uint64_t>(device()) << 32) ^ device();
  return name + "-" + Hex64(nonce).substr(0, 8);
}

}  // namespace

DdsDispatcher::DdsDispatcher(dds_entity_t participant, const pb::RunDefinition& definition,
                             const pb::DispatchSettings& settings, const std::atomic<bool>* interrupted)
    : participant_(participant),
      definition_(definition),
      settings_(settings),
      interrupted_(interrupted),
      run_id_(NewRunId(definition.name())),
      registry_(kBuildFingerprint, cgnp_WIRE_PROTOCOL_VERSION),
      schedule_(settings, dds::MaxBatchTasks(static_cast<size_t>(definition.genome_length()))),
      admission_(run_id_, settings.max_task_failures()),
      wait_(settings.no_worker_timeout_s()) {
  using dds::TopicKind;
  definition_.set_run_id(run_id_);
  content_hash_ = Fnv1a64(definition_.SerializeAsString());
  run_topic_ = dds::CreateTopic(participant, TopicKind::kRunDefinition);
  task_topic_ = dds::CreateTopic(participant, TopicKind::kTasks);
  result_topic_ = dds::CreateTopic(participant, TopicKind::kResults);
  status_topic_ = dds::CreateTopic(participant, TopicKind::kWorkerStatus);
  run_writer_ = dds::CreateWriter(participant, run_topic_.get(), TopicKind::kRunDefinition);
  // Reads its own run's definition back, to notice another writer disposing or replacing it.
  dds::Check(dds_set_topic_filter_and_arg(run_topic_.get(), ForThisRun, &run_id_), "setting the run filter");
  run_reader_ = dds::CreateReader(participant, run_topic_.get(), TopicKind::kRunDefinition);
  own_guid_ = dds::ParticipantGuid(participant);
  result_reader_ = dds::CreateReader(participant, result_topic_.get(), TopicKind::kResults);
  status_reader_ = dds::CreateReader(participant, status_topic_.get(), TopicKind::kWorkerStatus);
  waitset_ = dds::Entity(dds::Check(dds_create_waitset(participant), "creating a waitset"));
  result_condition_ = dds::Entity(dds::Check(dds_create_readcondition(result_reader_.get(), DDS_ANY_STATE), "condition"));
  status_condition_ = dds::Entity(dds::Check(dds_create_readcondition(status_reader_.get(), DDS_ANY_STATE), "condition"));
  dds::Check(dds_waitset_attach(waitset_.get(), result_condition_.get(), 0), "attaching");
  dds::Check(dds_waitset_attach(waitset_.get(), status_condition_.get(), 0), "attaching");
  PublishRunDefinition();
  spdlog::info("run {} published (definition {}, fingerprint \"{}\", commit {}) by participant {}", run_id_,
               Hex64(content_hash_), kBuildFingerprint, kBuildCommit, dds::GuidHex(own_guid_));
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
  msg.protocol_version = cgnp_WIRE_PROTOCOL_VERSION;
  msg.definition = definition_.SerializeAsString();
  dds::Write(run_writer_.get(), msg);
}

void DdsDispatcher::Quarantine(const std::string& worker) {
  std::set<std::uint64_t> held;
  if (!registry_.Quarantine(worker, held)) return;
  spdlog::warn("worker {} quarantined: it gets no more tasks and its results are dropped", worker);
  RequeueAll(held, "worker quarantined");
}

void DdsDispatcher::ReadStatus() {
  const auto alive = [&](dds_instance_handle_t h) { return dds::WriterMatched(status_reader_.get(), h); };
  const auto now = Clock::now();
  for (const dds::WorkerStatusMsg& s : dds::TakeWorkerStatus(status_reader_.get())) {
    const WorkerRegistry::Change change =
        registry_.Observe(s, [&] { return dds::WriterParticipant(status_reader_.get(), s.publication_handle); }, alive);
    if (change.impostor && drop_log_.Allow("impostor status", now))
      spdlog::warn("worker {}: a status from another participant than the live one that advertised it; dropped "
                   "(impostor_statuses counts them){}", s.worker_id, drop_log_.Suppressed("impostor status"));
    if (change.refused && drop_log_.Allow("registry full", now))
      spdlog::warn("worker {}: a status under a new id while {} workers are known, the most there is room for; "
                   "dropped (registry_full_statuses counts them: {}){}", s.worker_id, registry_.max_workers(),
                   registry_.refused_statuses(), drop_log_.Suppressed("registry full"));
    if (!change.ignored.empty() && drop_log_.Allow("ignored worker", now))
      spdlog::warn("ignoring worker {}: {}{}", s.worker_id, change.ignored, drop_log_.Suppressed("ignored worker"));
    if (change.joined) spdlog::info("worker {} joined ({} threads, capacity {})", s.worker_id, s.threads, s.capacity);
    if (change.gone) Gone(s.worker_id, change);
  }
  if (now < next_expiry_check_) return;
  next_expiry_check_ = now + kExpiryCheck;
  for (const auto& [id, change] : registry_.Expire(alive)) Gone(id, change);
}

void DdsDispatcher::Gone(const std::string& id, const WorkerRegistry::Change& change) {
  spdlog::warn("worker {} is gone; its {} tasks go to others", id, change.released.size());
  RequeueAll(change.released, "worker gone");
}

void DdsDispatcher::ReadRunDefinition() {
  const auto now = Clock::now();
  for (const dds::RunDefinitionMsg& r : dds::TakeRunDefinitions(run_reader_.get())) {
    if (r.run_id != run_id_) continue;
    const std::string writer = dds::WriterParticipant(run_reader_.get(), r.publication_handle);
    // Its own samples are the only ones that may change the instance; a state change whose
    // writer is unknown (it left) is somebody's dispose or unregistration all the same.
    if (!writer.empty() && writer == own_guid_) continue;
    reassert_due_ = true;
  }
  if (!reassert_due_ || now < next_reassert_) return;
  reassert_due_ = false;
  next_reassert_ = now + kReassertInterval;
  ++reasserts_;
  if (drop_log_.Allow("reassert", now))
    spdlog::warn("run {}: its definition was disposed or replaced by another participant; published again{}",
                 run_id_, drop_log_.Suppressed("reassert"));
  PublishRunDefinition();
}

void DdsDispatcher::RequeueAll(const std::set<std::uint64_t>& held, const char* why) {
  for (std::uint64_t task_id : held)
    if (schedule_.Requeue(task_id)) spdlog::debug("task {} back in the queue: {}", task_id, why);
}

std::string DdsDispatcher::ResultWriterParticipant(dds_instance_handle_t publication) {
  auto known = participant_of_.find(publication);
  if (known == participant_of_.end() || known->second.empty())
    known = participant_of_.insert_or_assign(publication, dds::WriterParticipant(result_reader_.get(), publication)).first;
  return known->second;
}

void DdsDispatcher::ReadResults() {
  for (const dds::ResultBatchMsg& batch : dds::TakeResultBatches(result_reader_.get())) {
    if (!admission_.AdmitBatch(batch, registry_, [&] { return ResultWriterParticipant(batch.publication_handle); }))
      continue;
    for (const dds::ResultMsg& r : batch.results) admission_.Admit(r, batch.worker_id, registry_, schedule_);
  }
}

void DdsDispatcher::CheckDeadlines() {
  for (const DispatchSchedule::Overdue& o : schedule_.TakeBackOverdue(registry_, Clock::now()))
    spdlog::warn("task {} held by {} for more than {:.1f} s; giving it to another worker", o.task_id, o.worker,
                 schedule_.Deadline());
}

bool DdsDispatcher::ReaderMatched(const std::string& id, WorkerRegistry::Worker& w) {
  if (w.matched) return true;
  dds::Entity& writer = task_writers_[id];
  if (!writer) writer = dds::CreateWriter(participant_, task_topic_.get(), dds::TopicKind::kTasks, dds::TaskPartition(id));
  dds_instance_handle_t handles[16];
  const dds_return_t n = dds_get_matched_subscriptions(writer.get(), handles, 16);
  std::set<std::string> readers;   // the participants with a task reader in its partition
  for (dds_return_t i = 0; i < n && i < 16; ++i) {
    dds_builtintopic_endpoint_t* endpoint = dds_get_matched_subscription_data(writer.get(), handles[i]);
    if (!endpoint) continue;
    readers.insert(dds::GuidText(endpoint->participant_key));
    dds_builtintopic_free_endpoint(endpoint);
  }
  w.matched = readers.count(w.participant) > 0;
  if (!w.matched && !w.rival_participant.empty() && readers.count(w.rival_participant)) {
    spdlog::warn("worker {}: the participant first seen under this id takes no tasks; the one that does takes its place",
                 id);
    registry_.Promote(id);
    w.matched = true;
  }
  return w.matched;
}

std::vector<std::string> DdsDispatcher::ReadyWorkers() {
  std::vector<std::string> ready;
  for (auto& [id, w] : registry_.workers())
    if (WorkerRegistry::Eligible(w) && !w.participant.empty() && ReaderMatched(id, w)) ready.push_back(id);
  return ready;
}

void DdsDispatcher::Dispatch() {
  if (schedule_.pending_count() == 0) return;
  for (const DispatchSchedule::Assignment& a : schedule_.Assign(registry_, ReadyWorkers(), Clock::now())) {
    dds::TaskBatchMsg batch{a.worker, run_id_, content_hash_, {}};
    for (size_t i : a.tasks) {
      const EvaluationTask& t = (*tasks_)[i];
      batch.tasks.push_back(dds::TaskMsg{t.task_id, t.genome, t.block ? t.block->begin : 0, t.block ? t.block->end : 0});
    }
    dds::Write(task_writers_[a.worker].get(), batch);
    seen_.insert(a.worker);
    tasks_sent_ += batch.tasks.size();
    ++batches_sent_;
  }
}

void DdsDispatcher::WaitForWork() {
  const auto now = Clock::now();
  if (schedule_.pending_count() == 0 || schedule_.SomeWorkerForPending(registry_)) {
    wait_.Served(now);
  } else if (wait_.Unserved(now) >= 0) {
    spdlog::info("waiting for workers: {} tasks queued, no matching worker that may take them (giving up after {} s)",
                 schedule_.pending_count(), settings_.no_worker_timeout_s());
  }
  dds_waitset_wait(waitset_.get(), nullptr, 0, std::chrono::duration_cast<std::chrono::nanoseconds>(kPoll).count());
}

std::vector<TaskResult> DdsDispatcher::EvaluateAll(const std::vector<EvaluationTask>& tasks) {
  tasks_ = &tasks;
  schedule_.Begin(tasks);
  wait_.Start(Clock::now());
  while (!schedule_.all_done()) {
    if (interrupted_ && *interrupted_) throw Interrupted();
    ReadStatus();
    ReadRunDefinition();
    ReadResults();
    if (schedule_.all_done()) break;
    CheckDeadlines();
    Dispatch();
    WaitForWork();
  }
  tasks_ = nullptr;
  return schedule_.Finish();
}

int DdsDispatcher::workers_alive() const {
  int n = 0;
  for (const auto& [id, w] : registry_.workers()) n += WorkerRegistry::Eligible(w) && w.matched;
  return n;
}

std::uint64_t DdsDispatcher::samples_dropped() const {
  return admission_.dropped() + registry_.impostor_statuses() + registry_.refused_statuses() + reasserts_;
}

std::uint64_t DdsDispatcher::worker_samples_dropped() const {
  std::uint64_t n = 0;
  for (const auto& [id, w] : registry_.workers()) n += w.alive ? w.status.samples_dropped : 0;
  return n;
}

nlohmann::json DdsDispatcher::Counters() const {
  nlohmann::json counters = {{"tasks_sent", tasks_sent_},
                             {"batches_sent", batches_sent_},
                             {"reassignments", schedule_.reassignments()},
                             {"ignored_workers", registry_.ignored_count()},
                             {"quarantined_workers", registry_.quarantined().size()},
                             {"impostor_statuses", registry_.impostor_statuses()},
                             {"registry_full_statuses", registry_.refused_statuses()},
                             {"run_definition_reasserts", reasserts_}};
  admission_.AddCounters(counters);
  return counters;
}

}  // namespace cgnp
