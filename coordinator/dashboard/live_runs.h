#ifndef CGNP_COORDINATOR_DASHBOARD_LIVE_RUNS_H_
#define CGNP_COORDINATOR_DASHBOARD_LIVE_RUNS_H_

#include <mutex>
#include <vector>

#include "dashboard/domain_readers.h"
#include "dashboard/live_history.h"
#include "dashboard/runs_json.h"
#include "dashboard/worker_table.h"
#include "progress_reader.h"
#include "progress_table.h"

namespace cgnp {

// What the dashboard knows of the domain: the runs (ProgressTable, the rule `monitor` uses),
// their curves (LiveHistory, each run's bound to the participant that first wrote its
// progress) and the workers (WorkerTable). The DDS thread folds samples in with Fold; the
// HTTP threads take a View.
class LiveRuns {
 public:
  // Takes what arrived on every topic since the last call and folds it in.
  void Fold(ProgressReader& progress, DomainReaders& domain);

  // The runs as they are now, beside the folders given (a copy of the tables; the history
  // locks itself and outlives the view).
  DashboardView View(std::vector<FolderRun> folders) const;

 private:
  void FoldProgress(ProgressReader& reader);
  void FoldGenerations(DomainReaders& domain);
  void FoldStatuses(DomainReaders& domain);

  mutable std::mutex mutex_;   // guards table_ and workers_
  ProgressTable table_;
  WorkerTable workers_;
  WorkerTable::Clock::time_point next_expiry_check_{};
  LiveHistory history_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_LIVE_RUNS_H_
