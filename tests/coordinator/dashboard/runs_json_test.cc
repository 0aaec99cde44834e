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

TEST(RunsJsonTest, AFolderThatJustStartedShowsItsStageFromItsRunJson) {
  const FolderRun run{.name = "tiny/keeper", .dir = "/runs/tiny/keeper",
                      .identity = RunIdentity{.run_id = "keeper-1", .name = "the keeper"}};
  const json row = RunsJson({{run}, {}, nullptr})["runs"][0];
  EXPECT_EQ(row["stage"], "the keeper");
  EXPECT_EQ(row["status"], "unfinished");
  EXPECT_TRUE(row["phase"].is_null()) << "no checkpoint yet";
  EXPECT_TRUE(row["generation"].is_null());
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

TEST(RunJsonTest, ALiveRunsCurveIsItsGenerationsAndItsWorkersEveryWorkerOnTheDomain) {
  LiveHistory history;
  const dds::Progress p = LiveRun();
  history.Bind(p.run_id, "own");
  for (int g = 0; g <= 2; ++g)
    history.Add("own", {.run_id = p.run_id, .generation = g, .phase = "ga", .best = 0.1 * g, .mean = 0.05, .min = 0});
  const std::vector<WorkerRow> workers = {
      {.id = "w1", .host = "h", .threads = 2, .capacity = 64, .in_hand = 3, .tasks_done = 100, .tasks_per_s = 12.5,
       .alive = true, .usable = true, .last_seen_s = 0.5},
      {.id = "w2", .host = "h", .threads = 1, .capacity = 32, .alive = false, .usable = true, .last_seen_s = 4}};
  const std::optional<json> run = RunJson({{}, {{p.run_id, p}}, &history, workers}, "dds/smoke-1a2b");
  ASSERT_TRUE(run);
  ASSERT_EQ((*run)["curve"].size(), 3u);
  EXPECT_EQ((*run)["curve"][2], (json{{"generation", 2}, {"max", 0.2}, {"mean", 0.05}, {"min", 0}}));
  ASSERT_EQ((*run)["workers"].size(), 2u);
  EXPECT_EQ((*run)["workers"][0]["tasks_per_s"], 12.5);
  EXPECT_EQ((*run)["workers"][0]["in_hand"], 3);
  EXPECT_EQ((*run)["workers"][1]["alive"], false);
  EXPECT_TRUE((*run)["workers"][1]["quarantined"].is_null()) << "on no topic: unknown";
  EXPECT_TRUE((*run)["seeds"].is_null()) << "a run alone";
}

TEST(RunJsonTest, LiveRunsOfOneStageAreOverlaid) {
  LiveHistory history;
  dds::Progress a = LiveRun(), b = LiveRun(), other = LiveRun();
  b.run_id = "smoke-3c4d";
  other.run_id = "keeper-5e6f";
  other.name = "keeper";
  for (const dds::Progress* p : {&a, &b, &other}) {
    history.Bind(p->run_id, "own");
    for (int g = 0; g <= 1; ++g)
      history.Add("own", {.run_id = p->run_id, .generation = g, .best = p == &a ? 1.0 + g : 3.0 + g});
  }
  const std::optional<json> run =
      RunJson({{}, {{a.run_id, a}, {b.run_id, b}, {other.run_id, other}}, &history}, "dds/smoke-1a2b");
  ASSERT_TRUE(run);
  const json& seeds = (*run)["seeds"];
  ASSERT_EQ(seeds["seeds"].size(), 2u) << "the keeper is another stage";
  EXPECT_EQ(seeds["spread"][1]["mean"], 3.0);
  EXPECT_EQ(seeds["spread"][1]["min"], 2.0);
  EXPECT_EQ(seeds["spread"][1]["max"], 4.0);
}

TEST(RunJsonTest, TheSeedFoldersOfAStageAreOverlaidFromEachSeedAndFromTheStagesFolder) {
  FolderRun seed3 = UnfinishedSeed(), seed4 = UnfinishedSeed(), stage = FinishedRun();
  seed4.name = "tiny/defending/seed_4";
  seed4.dir = "/runs/tiny/defending/seed_4";
  seed4.rows[1].max = 0.875;
  stage.name = "tiny/defending";
  stage.dir = "/runs/tiny/defending";
  const DashboardView view{{stage, seed3, seed4, FinishedRun()}, {}, nullptr};
  for (const char* id : {"folder/tiny/defending/seed_3", "folder/tiny/defending"}) {
    const std::optional<json> run = RunJson(view, id);
    ASSERT_TRUE(run) << id;
    const json& seeds = (*run)["seeds"];
    ASSERT_EQ(seeds["seeds"].size(), 2u) << id;
    EXPECT_EQ(seeds["seeds"][1]["id"], "folder/tiny/defending/seed_4");
    EXPECT_EQ(seeds["spread"][1]["n"], 2);
    EXPECT_EQ(seeds["spread"][1]["mean"], 0.75);
    EXPECT_TRUE((*run)["workers"].is_null());
  }
  EXPECT_TRUE((*RunJson(view, "folder/tiny/keeper"))["seeds"].is_null());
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
