// NetworkAnswer and ReplayAnswer: a run folder's networks drawn and replayed, and every bad
// request a JSON error with its status, never a crash.
#include "dashboard/run_networks.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "command_runner.h"
#include "finished_keeper_run.h"
#include "run_outputs/network_files.h"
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

}  // namespace
}  // namespace cgnp
