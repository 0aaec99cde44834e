#include "result_admission.h"

#include <algorithm>
#include <cmath>

#include <spdlog/spdlog.h>

namespace cgnp {
namespace {

TaskResult ResultOf(const dds::ResultMsg& r, const std::string& worker) {
  TaskResult out;
  out.ok = true;
  out.fitness = r.fitness;
  out.seconds = r.seconds;
  out.worker = worker;
  for (const auto& [name, value] : r.metrics) out.metrics[name] = value;
  out.block_records = r.block_records;
  return out;
}

}  // namespace

ResultAdmission::ResultAdmission(std::string run_id, int max_task_failures)
    : run_id_(std::move(run_id)), max_task_failures_(max_task_failures) {}

bool ResultAdmission::AdmitBatch(const dds::ResultBatchMsg& batch, const WorkerRegistry& registry,
                                 const std::function<std::string()>& writer_participant) {
  if (batch.run_id != run_id_) {
    foreign_run_ += batch.results.size();
    return false;
  }
  const WorkerRegistry::Worker* w = registry.Find(batch.worker_id);
  if (w && w->quarantined) {
    quarantined_results_ += batch.results.size();
    return false;
  }
  // Ids never advertised have no participant to check: their results are judged one by one.
  if (w && !w->participant.empty() && writer_participant() != w->participant) {
    impostor_ += batch.results.size();
    return false;
  }
  return true;
}

ResultAdmission::Verdict ResultAdmission::Judge(const dds::ResultMsg& r, const std::string& worker,
                                                const DispatchSchedule& schedule) const {
  if (r.ok && !std::isfinite(r.fitness)) return Verdict::kMalformed;
  if (r.ok && std::any_of(r.block_records.begin(), r.block_records.end(), [](double v) { return !std::isfinite(v); }))
    return Verdict::kMalformed;
  const std::optional<size_t> i = schedule.IndexOf(r.task_id);
  if (!i) return Verdict::kUnknownTask;
  const DispatchSchedule::TaskState& t = schedule.state(*i);
  if (t.done) return Verdict::kDuplicate;
  if (!t.sent_to.count(worker)) return Verdict::kUnsolicited;
  return r.ok ? Verdict::kAccepted : Verdict::kFailed;
}

void ResultAdmission::Count(Verdict verdict) {
  switch (verdict) {
    case Verdict::kMalformed: ++malformed_; break;
    case Verdict::kUnknownTask: ++unknown_task_; break;
    case Verdict::kDuplicate: ++duplicates_; break;
    case Verdict::kUnsolicited: ++unsolicited_; break;
    case Verdict::kFailed: ++failed_results_; break;
    case Verdict::kAccepted: break;
  }
}

ResultAdmission::Verdict ResultAdmission::Admit(const dds::ResultMsg& r, const std::string& worker,
                                                WorkerRegistry& registry, DispatchSchedule& schedule) {
  if (WorkerRegistry::Worker* w = registry.Find(worker)) w->in_flight.erase(r.task_id);   // its slot is free again
  const Verdict verdict = Judge(r, worker, schedule);
  Count(verdict);
  if (verdict != Verdict::kAccepted && verdict != Verdict::kFailed) return verdict;
  const size_t i = *schedule.IndexOf(r.task_id);
  schedule.RecordEvaluation(r.seconds);
  if (verdict == Verdict::kAccepted) {
    schedule.Complete(i, ResultOf(r, worker));
    return verdict;
  }
  const int failures = schedule.Fail(i, worker);
  spdlog::warn("task {} failed on {} ({} of {}): {}", r.task_id, worker, failures, max_task_failures_, r.error);
  if (failures >= max_task_failures_)
    throw RunFailure("task " + std::to_string(r.task_id) + " failed " + std::to_string(failures) +
                     " times; last: " + r.error);
  return verdict;
}

void ResultAdmission::AddCounters(nlohmann::json& counters) const {
  counters["duplicate_results"] = duplicates_;
  counters["foreign_run_results"] = foreign_run_;
  counters["unknown_task_results"] = unknown_task_;
  counters["malformed_results"] = malformed_;
  counters["failed_results"] = failed_results_;
  counters["quarantined_results"] = quarantined_results_;
  counters["unsolicited_results"] = unsolicited_;
  counters["impostor_results"] = impostor_;
}

}  // namespace cgnp
