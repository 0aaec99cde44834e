#ifndef CGNP_COORDINATOR_DASHBOARD_RUNS_JSON_H_
#define CGNP_COORDINATOR_DASHBOARD_RUNS_JSON_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dashboard/live_history.h"
#include "dashboard/run_folders.h"
#include "dashboard/worker_table.h"
#include "dds/progress.h"

namespace cgnp {

// What the dashboard's JSON endpoints answer, built from what it knows: the run folders
// below --runs and the live runs on the DDS domain. Plain functions of their inputs, so
// they are tested without files or DDS. A run's id says where it comes from:
// "folder/<name>" or "dds/<run id>".
inline constexpr char kFolderPrefix[] = "folder/";
inline constexpr char kDdsPrefix[] = "dds/";
//
// A row, the same keys for both sources (null where a source does not know):
//   id, source ("folder", "dds"), name, stage (the config's name), phase, generation
//   (GA generation, or G + hill-climbing round), generations (G), best, evaluations,
//   workers, elapsed_s, eta_s, status (done, failed, interrupted, unfinished, unreadable;
//   running or lost for a live run), message.
struct DashboardView {
  std::vector<FolderRun> folders;
  std::map<std::string, dds::Progress> live;   // by run id, as its first writer tells it (ProgressTable::runs)
  const LiveHistory* history = nullptr;
  std::vector<WorkerRow> workers = {};         // every worker on the domain
};

// GET /api/runs: {"runs": [row, ...]}, folders by name, then live runs by id.
nlohmann::json RunsJson(const DashboardView& view);

// GET /api/run?id=ID: {"run": row, "curve": [{generation, max, mean, min}, ...], "workers":
// [...], "seeds": SeedOverlay}. The curve is generations.csv (or the checkpoint's rows) for
// a folder, the run's cgnp_generation samples for a live run (LiveHistory). The workers, for
// a live run only (null for a folder), are every worker on the domain, which serves every
// run: {id, host, threads, capacity, in_hand, tasks_done, tasks_per_s, alive, usable,
// last_seen_s, samples_dropped, quarantined}, quarantined null (the coordinator's own
// judgement, on no topic). The seeds are the runs of the same `train --seeds` stage with
// their spread (seed_overlay.h), null for a run alone: for a folder, the seed_<S> folders
// beside it (or below it, for the stage's folder, where the chosen seed's files are copied);
// for a live run, the live runs of the same stage (config name). None for an unknown id.
std::optional<nlohmann::json> RunJson(const DashboardView& view, const std::string& id);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_RUNS_JSON_H_
