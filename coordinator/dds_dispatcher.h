#ifndef CGNP_COORDINATOR_DDS_DISPATCHER_H_
#define CGNP_COORDINATOR_DDS_DISPATCHER_H_

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "dds/entity.h"
#include "dds/messages.h"
#include "util/log_limiter.h"
#include "dispatch_schedule.h"
#include "evaluator.h"
#include "proto/training.pb.h"
#include "result_admission.h"
#include "worker_registry.h"
#include "worker_wait.h"

namespace cgnp {

// Farms a run's evaluations out to the workers on a DDS domain (assignment by the
// coordinator, docs/ARCHITECTURE.md "Dispatch"). This class is the transport: it publishes
// the run definition, reads worker statuses and results, writes task batches, and waits.
// The decisions are the policies':
//   - WorkerRegistry (worker_registry.h): which workers are alive, matching (build
//     fingerprint and protocol; the others are logged once, with the reason), quarantined,
//     and which tasks each holds; a worker that dies, is stopped or cut off (its status
//     instance loses liveliness, after the participant lease) has its tasks given to others;
//   - DispatchSchedule (dispatch_schedule.h): which task goes to which worker and when,
//     windows, deadlines, and results placed by task id;
//   - ResultAdmission (result_admission.h): which results are believed, and failures
//     (RunFailure at max_task_failures);
//   - WorkerWait (worker_wait.h): with no matching worker, it waits and says so, and gives
//     up after no_worker_timeout_s.
// Each worker gets its batches in its own partition of the task topic (a writer per worker,
// so a batch travels to its worker only), once the worker's task reader is matched; a
// worker that joins mid-generation is used on the next pass (within 0.1 s).
class DdsDispatcher : public Evaluator {
 public:
  DdsDispatcher(dds_entity_t participant, const pb::RunDefinition& definition,
                const pb::DispatchSettings& settings, const std::atomic<bool>* interrupted);
  ~DdsDispatcher() override;

  std::vector<TaskResult> EvaluateAll(const std::vector<EvaluationTask>& tasks) override;
  nlohmann::json Counters() const override;
  int workers_seen() const override { return static_cast<int>(seen_.size()); }
  // Eligible workers whose task reader is matched: those tasks can reach.
  int workers_alive() const override;
  std::vector<std::string> quarantined() const override { return registry_.quarantined(); }
  void Quarantine(const std::string& worker) override;

  const std::string& run_id() const { return run_id_; }
  // The stray or hostile samples dropped so far (dds::Progress::samples_dropped).
  std::uint64_t samples_dropped() const;
  // What its live workers say they dropped (dds::Progress::worker_samples_dropped).
  std::uint64_t worker_samples_dropped() const;

 private:
  using Clock = std::chrono::steady_clock;

  void PublishRunDefinition();
  void ReadStatus();
  void Gone(const std::string& id, const WorkerRegistry::Change& change);
  // Publishes the definition again when another participant disposed or replaced it (at most
  // every 100 ms), so that late workers and tools see the run as it is.
  void ReadRunDefinition();
  void ReadResults();
  // Puts the tasks a worker held back in the queue (it died, left or was quarantined).
  void RequeueAll(const std::set<std::uint64_t>& held, const char* why);
  // The GUID of the participant of the result writer behind `publication` (cached).
  std::string ResultWriterParticipant(dds_instance_handle_t publication);
  void CheckDeadlines();
  // The workers that may be sent tasks now: eligible, with a known participant, and their
  // task reader matched.
  std::vector<std::string> ReadyWorkers();
  void Dispatch();
  // Whether worker `id`'s task reader is matched by its task writer (made here when
  // missing): tasks written before that would be lost (the topic is volatile).
  bool ReaderMatched(const std::string& id, WorkerRegistry::Worker& w);
  void WaitForWork();

  dds_entity_t participant_;
  pb::RunDefinition definition_;
  pb::DispatchSettings settings_;
  const std::atomic<bool>* interrupted_;
  std::string run_id_;
  std::uint64_t content_hash_ = 0;
  dds::Entity run_topic_, task_topic_, result_topic_, status_topic_;
  dds::Entity run_writer_, run_reader_, result_reader_, status_reader_;
  std::string own_guid_;   // this participant's, to tell its own run definition samples
  dds::Entity waitset_, result_condition_, status_condition_;

  // The policies (plain classes); this class is their transport.
  WorkerRegistry registry_;
  DispatchSchedule schedule_;
  ResultAdmission admission_;
  WorkerWait wait_;

  std::map<std::string, dds::Entity> task_writers_;   // in each worker's partition (dds::TaskPartition)
  std::set<std::string> seen_;       // workers that were given work
  std::map<dds_instance_handle_t, std::string> participant_of_;   // result writers seen

  // The current EvaluateAll call.
  const std::vector<EvaluationTask>* tasks_ = nullptr;

  // Dispatch counters (summary.json "dispatch"); the policies keep the rest.
  std::uint64_t tasks_sent_ = 0, batches_sent_ = 0, reasserts_ = 0;

  // Timings that only move tasks or limit logging (never change a result).
  Clock::time_point next_expiry_check_{}, next_reassert_{};
  bool reassert_due_ = false;
  LogLimiter drop_log_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DDS_DISPATCHER_H_
