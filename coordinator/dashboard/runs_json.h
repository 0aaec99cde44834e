#ifndef CGNP_COORDINATOR_DASHBOARD_RUNS_JSON_H_
#define CGNP_COORDINATOR_DASHBOARD_RUNS_JSON_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dashboard/live_history.h"
#include "dashboard/run_folders.h"
#include "dds/progress.h"

namespace cgnp {

// What the dashboard's JSON endpoints answer, built from what it knows: the run folders
// below --runs and the live runs on the DDS domain. Plain functions of their inputs, so
// they are tested without files or DDS. A run's id says where it comes from:
// "folder/<name>" or "dds/<run id>".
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
};

// GET /api/runs: {"runs": [row, ...]}, folders by name, then live runs by id.
nlohmann::json RunsJson(const DashboardView& view);

// GET /api/run?id=ID: {"run": row, "curve": [{generation, max, mean, min}, ...]}, the curve
// from generations.csv (or the checkpoint's rows) for a folder, from the records seen for a
// live run (max is the best; a live run has no min). None for an unknown id.
std::optional<nlohmann::json> RunJson(const DashboardView& view, const std::string& id);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_RUNS_JSON_H_
