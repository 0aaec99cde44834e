#ifndef CGNP_COORDINATOR_PROGRESS_TABLE_H_
#define CGNP_COORDINATOR_PROGRESS_TABLE_H_

#include <map>
#include <string>

#include "dds/progress.h"

namespace cgnp {

// The runs on a domain as the records taken off cgnp_progress tell them, one entry per run
// id: the rule `monitor` and `dashboard` share for folding samples into what they show.
// Plain C++, tested without DDS.
class ProgressTable {
 public:
  enum class Change { kNone, kNewRun, kUpdated };

  // Folds one record in. A record without a run id is ignored; one without a name is an
  // instance-state change only (the run's writer disposed it or is gone), which keeps what
  // is known of the run and updates only `alive`.
  Change Merge(const dds::Progress& record);

  const std::map<std::string, dds::Progress>& runs() const { return runs_; }

 private:
  std::map<std::string, dds::Progress> runs_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_PROGRESS_TABLE_H_
