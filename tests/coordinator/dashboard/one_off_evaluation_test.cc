// OneOffEvaluations (POST /api/evaluate) on a finished keeper run: the network as it is and
// its edit evaluated on the same shots, each exactly as Evaluate scores the network file it
// answers with; off (403) without --allow-eval, and every bad request a JSON error with its
// status, never a crash.
#include "dashboard/one_off_evaluation.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "cgnp/network_io.h"
#include "command_runner.h"
#include "finished_keeper_run.h"
#include "dashboard/routes.h"
#include "scenarios/evaluation.h"
#include "scenarios/scenario_config.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

using nlohmann::json;
using testing::TempDir;

class OneOffEvaluationTest : public ::testing::Test {
 protected:
  OneOffEvaluationTest() { view_.folders.push_back(testing::FinishedKeeperRun(dir_.path())); }

  HttpResponse Post(const std::string& body) {
    return evaluations_.Answer(view_, HttpRequest{"/api/evaluate", {}, "POST", body});
  }

  json Evaluated(const std::string& body) {
    const HttpResponse r = Post(body);
    EXPECT_EQ(r.status, 200) << r.body;
    return r.status == 200 ? json::parse(r.body) : json();
  }

  // The error of a refused request, after checking its status.
  std::string Refused(const std::string& body, int status) {
    const HttpResponse r = Post(body);
    EXPECT_EQ(r.status, status) << body << ": " << r.body;
    EXPECT_EQ(r.content_type, "application/json");
    return json::parse(r.body).value("error", "");
  }

  // Evaluate of the network text `network` in the scenario text `scenario`, as JSON.
  json Expected(const std::string& network, const std::string& scenario, std::uint64_t seed) const {
    const std::string scenario_file = dir_.File("scenario.textproto", scenario);
    const std::string network_file = dir_.File("network.textproto", network);
    return EvaluationToJson(Evaluate(LoadNetwork(network_file).get(), LoadScenario(scenario_file), seed));
  }

  TempDir dir_;
  DashboardView view_;
  OneOffEvaluations evaluations_;
};

TEST_F(OneOffEvaluationTest, EvaluatesTheNetworkAndItsEditOnTheSameShotsAsEvaluateScoresTheirFiles) {
  const json r = Evaluated(R"({"id": "folder/keeper", "edits": [{"node": "nodes[1]", "compare": 120}]})");
  EXPECT_EQ(r["file"], "best.textproto");
  EXPECT_EQ(r["scenario"], "goal_keeper");
  EXPECT_EQ(r["shots"], 10) << "the training scenario's own shots";
  EXPECT_EQ(r["seed"], 3) << "the training's evaluation seed";
  EXPECT_NE(r["where"].get<std::string>().find("in-process"), std::string::npos);
  const std::string best = ReadFile(dir_ / "keeper/best.textproto");
  const std::string scenario = r["scenario_text"];
  EXPECT_EQ(r["original"], Expected(best, scenario, 3));
  EXPECT_EQ(r["edited"], Expected(r["edited_text"], scenario, 3));
  EXPECT_NE(r["edited"]["fitness"], r["original"]["fitness"]) << "the edit changes the play";
  EXPECT_NE(r["edited_text"].get<std::string>().find("compare: 120"), std::string::npos);

  // Shots and seed asked for; no edits: the network twice.
  const json same = Evaluated(R"({"id": "folder/keeper", "shots": 4, "seed": "11", "edits": []})");
  EXPECT_EQ(same["shots"], 4);
  EXPECT_EQ(same["seed"], 11);
  EXPECT_EQ(same["original"], same["edited"]);
  EXPECT_EQ(same["original"], Expected(best, same["scenario_text"], 11));
  EXPECT_EQ(same["original"]["metrics"]["shots"], 4);
}

TEST_F(OneOffEvaluationTest, RefusesBadRequestsWithAJsonErrorAndItsStatus) {
  EXPECT_NE(Refused("not json", 400).find("body: not JSON"), std::string::npos);
  EXPECT_NE(Refused(R"({"id": "folder/keeper", "shots": 5000})", 400).find("shots: must be"), std::string::npos);
  EXPECT_NE(Refused(R"({"id": "folder/keeper", "edits": [{"node": "nodes[1]", "speed_left": 1}]})", 400)
                .find("edits[0].speed_left: only a SetWheels node has it"),
            std::string::npos);
  // An edit of the right form that makes no network: BuildNetwork's message.
  EXPECT_NE(Refused(R"({"id": "folder/keeper", "edits": [{"node": "nodes[1]", "connections": [0, 11]}]})", 400)
                .find("edited network: nodes[1].connections[1]: 11 is not a node of this network"),
            std::string::npos);
  EXPECT_NE(Refused(R"({"id": "folder/nobody"})", 404).find("no run folder/nobody"), std::string::npos);
  EXPECT_NE(Refused(R"({"id": "dds/run-1"})", 409).find("not on the DDS domain"), std::string::npos);
  EXPECT_NE(Refused(R"({"id": "folder/keeper", "network": "../x"})", 400).find("without folders"), std::string::npos);
}

TEST_F(OneOffEvaluationTest, IsOffWithoutAllowEvalAndAPostOnly) {
  const std::function<DashboardView()> view = [&] { return view_; };
  const std::string body = R"({"id": "folder/keeper"})";
  const HttpResponse off = AnswerDashboard({"/api/evaluate", {}, "POST", body}, view, "");
  EXPECT_EQ(off.status, 403);
  EXPECT_NE(json::parse(off.body)["error"].get<std::string>().find("--allow-eval"), std::string::npos);
  EXPECT_EQ(AnswerDashboard({"/api/evaluate", {}, "POST", body}, view, "", &evaluations_).status, 200);
  EXPECT_EQ(AnswerDashboard({"/api/evaluate", {}}, view, "", &evaluations_).status, 405);
  // The run page shows its form only when evaluations are on (try.js reads data-eval).
  const std::string off_page = AnswerDashboard({"/run", {{"id", "folder/keeper"}}}, view, "").body;
  const std::string on_page = AnswerDashboard({"/run", {{"id", "folder/keeper"}}}, view, "", &evaluations_).body;
  EXPECT_NE(off_page.find("<body data-page=\"run\" data-eval=\"off\">"), std::string::npos);
  EXPECT_NE(on_page.find("<body data-page=\"run\" data-eval=\"on\">"), std::string::npos);
  EXPECT_EQ(AnswerDashboard({"/api/runs", {}, "POST", "{}"}, view, "", &evaluations_).status, 405);
}

// One at a time: a POST while another evaluates is refused with 429, not queued. A request
// that is not one answers 400 once it holds the evaluation (the lock is taken first), so
// asking with one until the slow evaluation ends sees 429 while it runs.
TEST_F(OneOffEvaluationTest, ASecondEvaluationWhileOneRunsIsRefusedWith429) {
  std::atomic<bool> done{false};
  HttpResponse slow;
  std::thread first([&] {
    slow = Post(R"({"id": "folder/keeper", "shots": 400, "edits": [{"node": "nodes[1]", "compare": 120}]})");
    done = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));   // the first takes the lock first
  int status = 0;
  std::string busy;
  while (!done) {
    const HttpResponse r = Post("not json");
    status = r.status;
    if (status == 429) {
      busy = json::parse(r.body).value("error", "");
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  first.join();
  EXPECT_EQ(slow.status, 200) << slow.body;
  EXPECT_EQ(status, 429) << "no request was refused while the evaluation ran";
  EXPECT_NE(busy.find("another one-off evaluation is running"), std::string::npos) << busy;
  EXPECT_EQ(Post("not json").status, 400) << "free again once it ended";
}

}  // namespace
}  // namespace cgnp
