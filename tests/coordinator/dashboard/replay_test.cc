// Replay: one shot or pursuit run of a network, cut from the evaluation the workers run:
// its outcome and its frames are the evaluation's own, and the same every time.
#include "dashboard/replay.h"

#include <gtest/gtest.h>

#include <sstream>

#include "cgnp/network_io.h"
#include "command_runner.h"
#include "scenarios/evaluation.h"
#include "scenarios/frame_log.h"
#include "scenarios/scenario_config.h"
#include "scenarios/shot_scenarios.h"
#include "scenarios/target_pursuit.h"
#include "util/input_error.h"

namespace cgnp {
namespace {

using nlohmann::json;
using testing::Source;

pb::Scenario Scenario(const std::string& file) { return LoadScenario(Source("configs/scenarios/" + file)); }

std::unique_ptr<Network> Golden(const std::string& stage) {
  return LoadNetwork(Source("tests/data/golden/" + stage + "/best.textproto"));
}

Evaluation Shots(const Network& network, pb::Scenario scenario, int shots, std::uint64_t seed,
                 EpisodeRecorder* recorder = nullptr) {
  scenario.mutable_goal_keeper()->set_shots(shots);
  return Evaluate(&network, scenario, seed, recorder);
}

std::string OutcomeOf(const Evaluation& before, const Evaluation& after) {
  if (after.Metric(shot_metric::kSaves) > before.Metric(shot_metric::kSaves)) return "save";
  if (after.Metric(shot_metric::kGoals) > before.Metric(shot_metric::kGoals)) return "goal";
  return "timeout";
}

// The robot's x in the FrameLog row of step `step` ("step,robot,0,x,...").
double RobotX(const std::string& csv, long step) {
  std::istringstream in(csv);
  std::string line;
  const std::string prefix = std::to_string(step) + ",robot,0,";
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) return std::stod(line.substr(prefix.size()));
  return 1e9;
}

TEST(ReplayTest, AKeepersShotIsTheShotTheEvaluationPlayedAfterTheShotsBefore) {
  const auto network = Golden("keeper");
  const pb::Scenario scenario = Scenario("goal_keeper_strict.textproto");
  for (int k : {0, 3}) {
    const json replay = Replay(*network, scenario, 3, k);
    const Evaluation before = k == 0 ? Evaluation{} : Shots(*network, scenario, k, 3);
    FrameLog log;
    const Evaluation after = Shots(*network, scenario, k + 1, 3, &log);
    EXPECT_EQ(replay["outcome"], OutcomeOf(before, after)) << k;
    const long first = static_cast<long>(before.Metric(shot_metric::kIterations));
    const long frames = static_cast<long>(after.Metric(shot_metric::kIterations)) - first;
    ASSERT_EQ(replay["frames"].size(), static_cast<std::size_t>(frames)) << k;
    EXPECT_NEAR(replay["frames"][0]["r"][0].get<double>(), RobotX(log.csv(), first), 0.006);
    EXPECT_NEAR(replay["frames"].back()["r"][0].get<double>(), RobotX(log.csv(), first + frames - 1), 0.006);
    EXPECT_EQ(replay["evaluation"], EvaluationToJson(after));
    EXPECT_EQ(replay["unit"], "shots");
    EXPECT_EQ(replay["count"], scenario.goal_keeper().shots());
    EXPECT_FALSE(replay["truncated"].get<bool>());
  }
}

TEST(ReplayTest, EveryFrameNamesTheNodeThatActedAndTheSameInputsGiveTheSameReplay) {
  const auto network = Golden("keeper");
  const pb::Scenario scenario = Scenario("goal_keeper_strict.textproto");
  const json replay = Replay(*network, scenario, 3, 1);
  EXPECT_EQ(replay, Replay(*network, scenario, 3, 1));
  EXPECT_NE(replay, Replay(*network, scenario, 4, 1)) << "another seed, other shots";
  bool nested = false;
  for (const json& frame : replay["frames"]) {
    ASSERT_TRUE(frame["n"].is_string()) << frame.dump();
    nested = nested || frame["n"].get<std::string>().find(".network.") != std::string::npos;
  }
  EXPECT_TRUE(nested) << "the keeper acts through its nested networks";
}

TEST(ReplayTest, APursuitRunIsTheScenariosRunBetweenItsCuts) {
  const auto network = Golden("pursuit");
  pb::Scenario scenario = Scenario("target_pursuit.textproto");
  pb::TargetPursuit& p = *scenario.mutable_target_pursuit();
  p.set_columns(2);
  p.set_rows(1);
  p.set_headings(2);
  p.set_ball_positions(1);
  int reached = 0;
  for (int k = 0; k < 4; ++k) {
    const json replay = Replay(*network, scenario, 0, k);
    EXPECT_EQ(replay["unit"], "runs");
    reached += replay["outcome"] == "reached";
    EXPECT_LE(replay["frames"].size(), 8u * 60u);
  }
  EXPECT_EQ(reached, Evaluate(network.get(), scenario, 0).Metric(pursuit_metric::kReached));
}

TEST(ReplayTest, RefusesAnIndexOutsideTheScenarioAndAScenarioWithoutShotsOrRuns) {
  const auto network = Golden("keeper");
  const pb::Scenario scenario = Scenario("smoke_goal_defending.textproto");
  EXPECT_THROW(Replay(*network, scenario, 0, 30), InputError);
  EXPECT_THROW(Replay(*network, scenario, 0, -1), InputError);
  EXPECT_THROW(Replay(*Golden("rotation"), Scenario("target_rotation.textproto"), 0, 0), InputError);
  EXPECT_EQ(Replay(*network, scenario, 0, 29)["index"], 29);
}

}  // namespace
}  // namespace cgnp
