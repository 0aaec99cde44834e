// NetworkAnswer and ReplayAnswer: a run folder's networks drawn and replayed, a live run's
// from the folder whose run.json names it, while it trains, and every bad request a JSON
// error with its status, never a crash.
#include "dashboard/run_networks.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "command_runner.h"
#include "finished_keeper_run.h"
#include "run_outputs/network_files.h"
#include "run_outputs/run_identity.h"
#include "util/hash.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Source;
using testing::TempDir;

// A finished keeper run: the pinned best network, trained by the keeper stage's config.
class RunNetworksTest : public ::testing::Test {
 protected:
  RunNetworksTest() {
    view_.folders.push_back(testing::FinishedKeeperRun(dir_.path()));
    FolderRun underway;
    underway.name = "underway";
    underway.dir = dir_ / "underway";
    fs::create_directories(underway.dir);
    view_.folders.push_back(underway);
  }

  HttpResponse Ask(const std::string& path, std::map<std::string, std::string> query) const {
    const HttpRequest request{path, std::move(query)};
    return path == "/api/network" ? NetworkAnswer(view_, request) : ReplayAnswer(view_, request);
  }

  // The error of a refused request, after checking its status.
  std::string Refused(const std::string& path, std::map<std::string, std::string> query, int status) const {
    const HttpResponse r = Ask(path, std::move(query));
    EXPECT_EQ(r.status, status) << r.body;
    EXPECT_EQ(r.content_type, "application/json");
    return json::parse(r.body).value("error", "");
  }

  TempDir dir_;
  DashboardView view_;
};

TEST_F(RunNetworksTest, DrawsTheBestNetworkAndReplaysAShotOfTheScenarioItTrainedOn) {
  const HttpResponse network = Ask("/api/network", {{"id", "folder/keeper"}});
  ASSERT_EQ(network.status, 200) << network.body;
  const json graph = json::parse(network.body);
  EXPECT_EQ(graph["file"], kBestNetworkFile);
  EXPECT_EQ(graph["files"], json::array({kBestNetworkFile}));
  EXPECT_GT(graph["graph"]["node_count"].get<int>(), graph["graph"]["nodes"].size());

  const HttpResponse replay = Ask("/api/replay", {{"id", "folder/keeper"}, {"shot", "2"}, {"seed", "7"}});
  ASSERT_EQ(replay.status, 200) << replay.body;
  const json r = json::parse(replay.body);
  EXPECT_EQ(r["scenario"], "goal_keeper");
  EXPECT_EQ(r["index"], 2);
  EXPECT_EQ(r["seed"], 7);
  EXPECT_TRUE(r["config_unchanged"].get<bool>());
  EXPECT_NE(r["scenario_text"].get<std::string>().find("goal_keeper"), std::string::npos);
  EXPECT_GT(r["frames"].size(), 0u);
  // The training's evaluation seed (the config's: 3) when none is asked for.
  EXPECT_EQ(json::parse(Ask("/api/replay", {{"id", "folder/keeper"}}).body)["seed"], 3);
}

TEST_F(RunNetworksTest, RefusesBadRequestsWithAJsonErrorAndItsStatus) {
  EXPECT_NE(Refused("/api/network", {{"id", "folder/nothing"}}, 404).find("no run"), std::string::npos);
  EXPECT_NE(Refused("/api/network", {{"id", "dds/run-1"}}, 409).find("live run"), std::string::npos);
  Refused("/api/network", {{"id", "folder/underway"}}, 409);
  Refused("/api/network", {{"id", "folder/keeper"}, {"network", "../keeper/best.textproto"}}, 400);
  Refused("/api/network", {{"id", "folder/keeper"}, {"network", ".hidden"}}, 400);
  Refused("/api/network", {{"id", "folder/keeper"}, {"network", "ga_best.textproto"}}, 404);
  WriteFileAtomically(dir_ / "keeper/broken.textproto", "nodes { if_statement { compare: ");
  EXPECT_NE(Refused("/api/network", {{"id", "folder/keeper"}, {"network", "broken.textproto"}}, 422).find("broken"),
            std::string::npos);
  Refused("/api/replay", {{"id", "folder/keeper"}, {"shot", "-1"}}, 400);
  Refused("/api/replay", {{"id", "folder/keeper"}, {"shot", "1e3"}}, 400);
  Refused("/api/replay", {{"id", "folder/keeper"}, {"seed", "99999999999999999999"}}, 400);
  EXPECT_NE(Refused("/api/replay", {{"id", "folder/keeper"}, {"shot", "100000"}}, 400).find("no shot 100000"),
            std::string::npos);
  fs::copy_file(Source("tests/data/golden/keeper/best.textproto"), dir_ / "underway/best.textproto");
  EXPECT_NE(Refused("/api/replay", {{"id", "folder/underway"}}, 409).find("summary.json"), std::string::npos);
}

// A keeper run still training, as ReadRunFolder reads its files: run.json (live run
// keeper-0123abcd, the keeper stage's config at the tiny preset) and gen0_best (the pinned
// best network), no summary.json yet.
FolderRun TrainingKeeperRun(const fs::path& dir) {
  fs::create_directories(dir);
  const std::string config = Source("configs/stages/keeper.textproto");
  WriteRunIdentity((dir / kRunIdentityFile).string(),
                   RunIdentity{.run_id = "keeper-0123abcd", .name = "keeper", .config_path = config, .preset = "tiny",
                               .config_content_hash = Hex64(Fnv1a64(ReadFile(config)))});
  fs::copy_file(Source("tests/data/golden/keeper/best.textproto"), dir / kGen0BestNetworkFile);
  return ReadRunFolder("training", dir);
}

TEST_F(RunNetworksTest, ALiveRunIsDrawnAndReplayedWhileItTrainsFromTheFolderItsRunJsonNames) {
  view_.folders.push_back(TrainingKeeperRun(dir_ / "training"));
  ASSERT_EQ(view_.folders.back().error, "");
  ASSERT_FALSE(view_.folders.back().summary);
  const HttpResponse network = Ask("/api/network", {{"id", "dds/keeper-0123abcd"}});
  ASSERT_EQ(network.status, 200) << network.body;
  EXPECT_EQ(json::parse(network.body)["file"], kGen0BestNetworkFile);
  EXPECT_EQ(json::parse(network.body)["id"], "dds/keeper-0123abcd");

  // The same network in the same scenario as the finished run's: the same replay, frame for
  // frame, by its live id and by its folder's.
  const json finished = json::parse(Ask("/api/replay", {{"id", "folder/keeper"}, {"shot", "2"}}).body);
  for (const char* id : {"dds/keeper-0123abcd", "folder/training"}) {
    const HttpResponse replay = Ask("/api/replay", {{"id", id}, {"shot", "2"}});
    ASSERT_EQ(replay.status, 200) << id << ": " << replay.body;
    const json r = json::parse(replay.body);
    EXPECT_EQ(r["file"], kGen0BestNetworkFile);
    EXPECT_EQ(r["seed"], 3) << "the training's evaluation seed, from run.json's config";
    EXPECT_TRUE(r["config_unchanged"].get<bool>());
    EXPECT_EQ(r["scenario_text"], finished["scenario_text"]);
    EXPECT_EQ(r["outcome"], finished["outcome"]);
    EXPECT_EQ(r["frames"], finished["frames"]) << id;
  }
}

TEST_F(RunNetworksTest, ALiveRunWithoutAFolderIsRefusedSayingToPassItWithRuns) {
  view_.folders.push_back(TrainingKeeperRun(dir_ / "training"));
  for (const char* path : {"/api/network", "/api/replay"}) {
    const std::string error = Refused(path, {{"id", "dds/keeper-ffffffff"}}, 409);
    EXPECT_NE(error.find("--runs"), std::string::npos) << error;
    EXPECT_NE(error.find("dds/keeper-ffffffff"), std::string::npos) << error;
  }
  Refused("/api/network", {{"id", "dds/"}}, 409);
  // An --in-process run's run.json has no run id: no live id finds it.
  WriteRunIdentity((dir_.path() / "training" / kRunIdentityFile).string(),
                   RunIdentity{.config_path = Source("configs/stages/keeper.textproto"), .preset = "tiny"});
  view_.folders.back() = ReadRunFolder("training", dir_ / "training");
  Refused("/api/network", {{"id", "dds/"}}, 409);
  EXPECT_EQ(Ask("/api/replay", {{"id", "folder/training"}}).status, 200) << "its folder's replay all the same";
}

}  // namespace
}  // namespace cgnp
