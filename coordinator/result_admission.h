#ifndef CGNP_COORDINATOR_RESULT_ADMISSION_H_
#define CGNP_COORDINATOR_RESULT_ADMISSION_H_

#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "dispatch_schedule.h"
#include "dds/messages.h"
#include "worker_registry.h"

namespace cgnp {

// Which results the coordinator believes, and what each one does to the schedule. Plain
// data: the caller takes samples off DDS and hands them in.
//
// A result batch is dropped whole (and its results counted) when it is of another run, when
// its worker is quarantined, or when it claims a worker id that another participant
// advertised (an impostor). Each result of an admitted batch frees its worker's slot, then
// is dropped and counted when it is malformed (ok with a fitness, or a shot slice's record, that is not finite: as if
// never received, the deadline sends the task elsewhere), of a task not in this call, of a
// task done already (the first result wins; determinism makes any copy as good as another),
// or from a worker the task was never sent to. What is left is believed: an error result is
// a failure of the task (retried elsewhere; RunFailure at max_task_failures), an ok one
// completes it.
class ResultAdmission {
 public:
  enum class Verdict {
    kAccepted, kFailed,                                     // believed
    kMalformed, kUnknownTask, kDuplicate, kUnsolicited,    // dropped
  };

  ResultAdmission(std::string run_id, int max_task_failures);

  // Whether to look at batch `batch` at all. `writer_participant` gives the GUID of the
  // participant that wrote it; it is called only when the claimed worker's is known.
  bool AdmitBatch(const dds::ResultBatchMsg& batch, const WorkerRegistry& registry,
                  const std::function<std::string()>& writer_participant);

  // Judges one result of an admitted batch from `worker` and applies it. Throws RunFailure
  // when the task has now failed max_task_failures times.
  Verdict Admit(const dds::ResultMsg& result, const std::string& worker, WorkerRegistry& registry,
                DispatchSchedule& schedule);

  // Adds the counts of dropped and failed results to `counters` (summary.json "dispatch").
  void AddCounters(nlohmann::json& counters) const;
  // The results dropped as stray or hostile: other runs, impostors, unknown tasks, malformed
  // or unsolicited (duplicates and quarantined workers' results are not an attack).
  std::uint64_t dropped() const { return foreign_run_ + impostor_ + unknown_task_ + malformed_ + unsolicited_; }

 private:
  Verdict Judge(const dds::ResultMsg& r, const std::string& worker, const DispatchSchedule& schedule) const;
  void Count(Verdict verdict);

  std::string run_id_;
  int max_task_failures_;
  std::uint64_t duplicates_ = 0, foreign_run_ = 0, unknown_task_ = 0, malformed_ = 0, failed_results_ = 0,
                quarantined_results_ = 0, unsolicited_ = 0, impostor_ = 0;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_RESULT_ADMISSION_H_
