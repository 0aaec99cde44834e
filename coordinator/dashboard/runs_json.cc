#include "dashboard/runs_json.h"

#include <algorithm>
#include <filesystem>

#include "dashboard/seed_overlay.h"

namespace cgnp {
namespace {

using nlohmann::json;

bool IsSeedFolder(const std::filesystem::path& dir) { return dir.filename().string().rfind("seed_", 0) == 0; }

// A run without a summary has no config name on disk: its folder says which stage it is,
// the parent's for a seed of `train --seeds` (seed_<S>).
std::string StageOfFolder(const FolderRun& run) {
  const std::filesystem::path dir(run.dir);
  return (IsSeedFolder(dir) ? dir.parent_path() : dir).filename().string();
}

double BestOfRows(const std::vector<GenerationRow>& rows) {
  double best = rows.front().max;
  for (const GenerationRow& row : rows) best = std::max(best, row.max);
  return best;
}

void AddSummary(json& row, const FolderRun& run, const RunSummary& s) {
  row.update({{"stage", s.name}, {"status", s.status}, {"phase", s.status}, {"evaluations", s.evaluations},
              {"workers", s.workers_seen}, {"elapsed_s", s.wall_seconds}, {"message", s.message}});
  if (s.done()) row["best"] = s.best_fitness;
  else if (!run.rows.empty()) row["best"] = BestOfRows(run.rows);
  if (!run.rows.empty()) row["generation"] = run.rows.back().generation;
  else if (s.generation >= 0) row["generation"] = s.generation;
  if (s.done() && !run.rows.empty()) row["generations"] = run.rows.back().generation - s.hc_rounds;
}

// run.json names the stage from the run's start; before its first checkpoint it has no phase.
void AddCheckpoint(json& row, const FolderRun& run) {
  row.update({{"stage", run.identity ? run.identity->name : StageOfFolder(run)}, {"status", "unfinished"},
              {"phase", run.checkpoint_phase.empty() ? json(nullptr) : json(run.checkpoint_phase)},
              {"elapsed_s", run.checkpoint_seconds}});
  if (run.checkpoint_phase == "hill_climbing") row["generations"] = run.checkpoint_generation;
  if (run.rows.empty()) return;
  row.update({{"generation", run.rows.back().generation}, {"evaluations", run.rows.back().evaluations},
              {"best", BestOfRows(run.rows)}});
}

json EmptyRow(const std::string& id, const std::string& source, const std::string& name) {
  json row = {{"id", id}, {"source", source}, {"name", name}};
  for (const char* key : {"stage", "phase", "generation", "generations", "best", "mean", "evaluations", "evaluations_total", "workers",
                          "elapsed_s", "eta_s", "status", "message"})
    row[key] = nullptr;
  return row;
}

json FolderRow(const FolderRun& run) {
  json row = EmptyRow(kFolderPrefix + run.name, "folder", run.name);
  if (run.summary) AddSummary(row, run, *run.summary);
  else AddCheckpoint(row, run);
  if (!run.error.empty()) {
    row["status"] = "unreadable";
    row["message"] = run.error;
  }
  return row;
}

// A live run's status: how it ended when it said so, else whether its coordinator is still
// there (a run whose writer is gone without a last word was lost).
std::string LiveStatus(const dds::Progress& p) {
  if (p.phase == "done" || p.phase == "failed" || p.phase == "interrupted") return p.phase;
  return p.alive ? "running" : "lost";
}

json LiveRow(const dds::Progress& p) {
  json row = EmptyRow(kDdsPrefix + p.run_id, "dds", p.run_id);
  row.update({{"stage", p.name}, {"phase", p.phase}, {"generation", p.generation}, {"generations", p.generations},
              {"best", p.best}, {"mean", p.mean}, {"evaluations", p.evaluations_done},
              {"evaluations_total", p.evaluations_total}, {"workers", p.workers_alive}, {"elapsed_s", p.elapsed_s},
              {"status", LiveStatus(p)}, {"message", p.message}});
  if (p.eta_s >= 0) row["eta_s"] = p.eta_s;
  return row;
}

json FolderCurve(const FolderRun& run) {
  json curve = json::array();
  for (const GenerationRow& r : run.rows)
    curve.push_back({{"generation", r.generation}, {"max", r.max}, {"mean", r.mean}, {"min", r.min}});
  return curve;
}

std::vector<LivePoint> LivePoints(const LiveHistory* history, const std::string& run_id) {
  return history == nullptr ? std::vector<LivePoint>{} : history->Points(run_id);
}

json LiveCurve(const std::vector<LivePoint>& points) {
  json curve = json::array();
  for (const LivePoint& p : points)
    curve.push_back({{"generation", p.generation}, {"max", p.max}, {"mean", p.mean}, {"min", p.min}});
  return curve;
}

json WorkersJson(const std::vector<WorkerRow>& workers) {
  json list = json::array();
  for (const WorkerRow& w : workers)
    list.push_back({{"id", w.id}, {"host", w.host}, {"threads", w.threads}, {"capacity", w.capacity},
                    {"in_hand", w.in_hand}, {"tasks_done", w.tasks_done}, {"tasks_per_s", w.tasks_per_s},
                    {"alive", w.alive}, {"usable", w.usable}, {"last_seen_s", w.last_seen_s},
                    {"samples_dropped", w.samples_dropped}, {"quarantined", nullptr}});
  return list;
}

// The folder whose seed_<S> folders are `run`'s seed group: its parent for a seed, itself
// otherwise (a stage's folder, beside its seeds).
std::filesystem::path SeedParent(const FolderRun& run) {
  const std::filesystem::path dir(run.dir);
  return IsSeedFolder(dir) ? dir.parent_path() : dir;
}

SeedCurve FolderSeed(const FolderRun& run) {
  SeedCurve seed{kFolderPrefix + run.name, run.name, {}};
  for (const GenerationRow& r : run.rows) seed.best.emplace_back(r.generation, r.max);
  return seed;
}

json FolderSeeds(const DashboardView& view, const FolderRun& run) {
  const std::filesystem::path parent = SeedParent(run);
  std::vector<SeedCurve> seeds;
  for (const FolderRun& other : view.folders) {
    const std::filesystem::path dir(other.dir);
    if (IsSeedFolder(dir) && dir.parent_path() == parent) seeds.push_back(FolderSeed(other));
  }
  return SeedOverlay(seeds);
}

json LiveSeeds(const DashboardView& view, const dds::Progress& run) {
  std::vector<SeedCurve> seeds;
  for (const auto& [id, p] : view.live) {
    if (p.name != run.name) continue;
    SeedCurve seed{kDdsPrefix + id, id, {}};
    for (const LivePoint& point : LivePoints(view.history, id)) seed.best.emplace_back(point.generation, point.max);
    seeds.push_back(std::move(seed));
  }
  return SeedOverlay(seeds);
}

bool StartsWith(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

}  // namespace

json RunsJson(const DashboardView& view) {
  json runs = json::array();
  for (const FolderRun& run : view.folders) runs.push_back(FolderRow(run));
  for (const auto& [id, p] : view.live) runs.push_back(LiveRow(p));
  return {{"runs", runs}};
}

std::optional<json> RunJson(const DashboardView& view, const std::string& id) {
  if (StartsWith(id, kFolderPrefix)) {
    const std::string name = id.substr(sizeof kFolderPrefix - 1);
    for (const FolderRun& run : view.folders)
      if (run.name == name)
        return json{{"run", FolderRow(run)}, {"curve", FolderCurve(run)}, {"workers", nullptr},
                    {"seeds", FolderSeeds(view, run)}};
  } else if (StartsWith(id, kDdsPrefix)) {
    const auto it = view.live.find(id.substr(sizeof kDdsPrefix - 1));
    if (it != view.live.end())
      return json{{"run", LiveRow(it->second)}, {"curve", LiveCurve(LivePoints(view.history, it->first))},
                  {"workers", WorkersJson(view.workers)}, {"seeds", LiveSeeds(view, it->second)}};
  }
  return std::nullopt;
}

}  // namespace cgnp
