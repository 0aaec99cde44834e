// RunsJson and RunJson: the dashboard's JSON endpoints from run folders and live runs, with
// no files and no DDS (the folders as ReadRunFolder would give them).
#include "dashboard/runs_json.h"

#include <gtest/gtest.h>

namespace cgnp {
namespace {

using nlohmann::json;

FolderRun FinishedRun() {
  RunSummary s;
  s.name = "keeper";
  s.status = "done";
  s.best_fitness = 0.875;
  s.hc_rounds = 2;
  s.evaluations = 90;
  s.wall_seconds = 12.5;
  s.workers_seen = 3;
  return {.name = "tiny/keeper",
          .dir = "/runs/tiny/keeper",
          .summary = s,
          .rows = {{0, 0.5, 0.2, 0.0, 16, 1}, {1, 0.75, 0.3, 0.1, 30, 1}, {2, 0.8, 0.4, 0.1, 44, 1},
                   {3, 0.875, 0.8, 0.7, 90, 1}, {4, 0.875, 0.8, 0.7, 90, 1}}};
}

FolderRun UnfinishedSeed() {
  return {.name = "tiny/defending/seed_3",
          .dir = "/runs/tiny/defending/seed_3",
          .rows = {{0, 0.5, 0.2, 0.0, 16, 1}, {1, 0.625, 0.3, 0.1, 30, 1}},
          .checkpoint_phase = "ga",
          .checkpoint_generation = 1,
          .checkpoint_seconds = 4};
}

dds::Progress LiveRun() {
  return {.run_id = "smoke-1a2b", .name = "smoke", .phase = "ga", .generation = 2, .generations = 4, .best = 0.25,
          .mean = 0.125, .evaluations_done = 40, .evaluations_total = 80, .workers_alive = 2, .elapsed_s = 3,
          .eta_s = 3};
}

TEST(RunsJsonTest, AFinishedFolderShowsItsSummary) {
  const json row = RunsJson({{FinishedRun()}, {}, nullptr})["runs"][0];
  EXPECT_EQ(row["id"], "folder/tiny/keeper");
  EXPECT_EQ(row["source"], "folder");
  EXPECT_EQ(row["name"], "tiny/keeper");
  EXPECT_EQ(row["stage"], "keeper");
  EXPECT_EQ(row["status"], "done");
  EXPECT_EQ(row["phase"], "done");
  EXPECT_EQ(row["generation"], 4);
  EXPECT_EQ(row["generations"], 2);   // the last row less the hill-climbing rounds
  EXPECT_EQ(row["best"], 0.875);
  EXPECT_EQ(row["evaluations"], 90);
  EXPECT_EQ(row["workers"], 3);
  EXPECT_EQ(row["elapsed_s"], 12.5);
  EXPECT_TRUE(row["eta_s"].is_null());
}

TEST(RunsJsonTest, AFolderUnderWayShowsItsCheckpointAndItsStageFromTheFolder) {
  const json row = RunsJson({{UnfinishedSeed()}, {}, nullptr})["runs"][0];
  EXPECT_EQ(row["stage"], "defending");
  EXPECT_EQ(row["status"], "unfinished");
  EXPECT_EQ(row["phase"], "ga");
  EXPECT_EQ(row["generation"], 1);
  EXPECT_TRUE(row["generations"].is_null());
  EXPECT_EQ(row["best"], 0.625);
  EXPECT_EQ(row["evaluations"], 30);
  EXPECT_EQ(row["elapsed_s"], 4);
}

TEST(RunsJsonTest, AnUnreadableFolderSaysWhy) {
  FolderRun run;
  run.name = "broken";
  run.dir = "/runs/broken";
  run.error = "/runs/broken/summary.json: not JSON";
  const json row = RunsJson({{run}, {}, nullptr})["runs"][0];
  EXPECT_EQ(row["status"], "unreadable");
  EXPECT_EQ(row["message"], run.error);
}

TEST(RunsJsonTest, ALiveRunShowsItsProgressAndWhetherItsCoordinatorIsThere) {
  dds::Progress p = LiveRun();
  json row = RunsJson({{}, {{p.run_id, p}}, nullptr})["runs"][0];
  EXPECT_EQ(row["id"], "dds/smoke-1a2b");
  EXPECT_EQ(row["source"], "dds");
  EXPECT_EQ(row["stage"], "smoke");
  EXPECT_EQ(row["generation"], 2);
  EXPECT_EQ(row["generations"], 4);
  EXPECT_EQ(row["best"], 0.25);
  EXPECT_EQ(row["evaluations"], 40);
  EXPECT_EQ(row["workers"], 2);
  EXPECT_EQ(row["eta_s"], 3);
  EXPECT_EQ(row["status"], "running");
  p.alive = false;
  EXPECT_EQ(RunsJson({{}, {{p.run_id, p}}, nullptr})["runs"][0]["status"], "lost");
  p.phase = "done";
  EXPECT_EQ(RunsJson({{}, {{p.run_id, p}}, nullptr})["runs"][0]["status"], "done");
  p.eta_s = -1;
  EXPECT_TRUE(RunsJson({{}, {{p.run_id, p}}, nullptr})["runs"][0]["eta_s"].is_null());
}

TEST(RunsJsonTest, EveryRowHasTheSameKeys) {
  const dds::Progress p = LiveRun();
  const json runs = RunsJson({{FinishedRun(), UnfinishedSeed()}, {{p.run_id, p}}, nullptr})["runs"];
  ASSERT_EQ(runs.size(), 3u);
  for (const json& row : runs) {
    std::vector<std::string> keys;
    for (const auto& [key, value] : row.items()) keys.push_back(key);
    std::vector<std::string> first;
    for (const auto& [key, value] : runs[0].items()) first.push_back(key);
    EXPECT_EQ(keys, first);
  }
}

TEST(RunJsonTest, AFolderRunsCurveIsItsRows) {
  const std::optional<json> run = RunJson({{FinishedRun()}, {}, nullptr}, "folder/tiny/keeper");
  ASSERT_TRUE(run);
  EXPECT_EQ((*run)["run"]["name"], "tiny/keeper");
  ASSERT_EQ((*run)["curve"].size(), 5u);
  EXPECT_EQ((*run)["curve"][1], (json{{"generation", 1}, {"max", 0.75}, {"mean", 0.3}, {"min", 0.1}}));
}

TEST(RunJsonTest, ALiveRunsCurveIsWhatTheDashboardSaw) {
  LiveHistory history;
  dds::Progress p = LiveRun();
  for (int g = 0; g <= 2; ++g) {
    p.generation = g;
    p.best = 0.1 * g;
    history.Add(p);
  }
  const std::optional<json> run = RunJson({{}, {{p.run_id, p}}, &history}, "dds/smoke-1a2b");
  ASSERT_TRUE(run);
  ASSERT_EQ((*run)["curve"].size(), 3u);
  EXPECT_EQ((*run)["curve"][2], (json{{"generation", 2}, {"max", p.best}, {"mean", p.mean}}));
}

TEST(RunJsonTest, AnUnknownIdHasNone) {
  const DashboardView view{{FinishedRun()}, {}, nullptr};
  EXPECT_FALSE(RunJson(view, "folder/tiny"));
  EXPECT_FALSE(RunJson(view, "dds/tiny/keeper"));
  EXPECT_FALSE(RunJson(view, "tiny/keeper"));
  EXPECT_FALSE(RunJson(view, ""));
}

}  // namespace
}  // namespace cgnp
