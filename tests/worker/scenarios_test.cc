// The scenarios with the reference controllers: measured behaviour, held with thresholds a
// broken physics or a flipped sign would miss (figures in the README, "Simulation").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "cgnp/network_io.h"
#include "scenarios/controller.h"
#include "scenarios/evaluation.h"
#include "scenarios/goal_defending.h"
#include "scenarios/goal_keeper.h"
#include "scenarios/scenario_config.h"
#include "scenarios/scenario_types.h"
#include "scenarios/shot_player.h"
#include "scenarios/shot_scenarios.h"
#include "scenarios/shots.h"
#include "sim/geometry.h"
#include "sim/world.h"
#include "util/random.h"

namespace cgnp {
namespace {

std::string SourcePath(const std::string& relative) { return std::string(CGNP_SOURCE_DIR) + "/" + relative; }

pb::Scenario Scenario(const std::string& name, int shots = 0) {
  pb::Scenario s = LoadScenario(SourcePath("configs/scenarios/" + name + ".textproto"));
  if (shots && s.has_goal_defending()) s.mutable_goal_defending()->set_shots(shots);
  if (shots && s.has_goal_keeper()) s.mutable_goal_keeper()->set_shots(shots);
  return s;
}

Evaluation Eval(const std::string& network, const pb::Scenario& scenario, std::uint64_t seed = kDefaultSeed) {
  return Evaluate(LoadNetwork(SourcePath(network)).get(), scenario, seed);
}

TEST(ScenariosTest, WithNoKeeperEveryShotIsAGoal) {
  const Evaluation e = Evaluate(nullptr, Scenario("goal_defending", 300), 7);
  EXPECT_EQ(e.metrics.at("goals"), 300);
}

TEST(ScenariosTest, PongKeeperSavesWhatAStillKeeperCannot) {
  const pb::Scenario shots = Scenario("goal_defending", 300);
  const Evaluation still = Eval("configs/networks/still_keeper.textproto", shots);
  const Evaluation pong = Eval("configs/networks/pong_keeper.textproto", shots);
  // Measured on the default 1000 shots: the still keeper saves 48.2% (it covers 75 of the
  // mouth's 400 mm, and shots aim at the middle as often as at the posts), Pong 100%.
  EXPECT_LT(still.metrics.at("save_rate"), 0.55);
  EXPECT_GT(pong.metrics.at("save_rate"), 0.97);
  EXPECT_GT(pong.fitness, still.fitness);
}

// Goal Defending's shots with the ShotPlayer in reach: the outcome of each of `shots` under
// `rule`, with or without the early stop, each in a world of its own: Box2D's broad phase
// remembers earlier shots' steps, so a shot stopped early would nudge the next one's floats.
struct PlayedShots {
  std::vector<ShotOutcome> outcomes;
  ShotTotals totals;
};
PlayedShots PlayDefending(const std::string& network, const std::vector<Shot>& shots,
                          pb::ShotDistribution::OutcomeRule rule, bool early_stop = true) {
  pb::Scenario scenario = Scenario("goal_defending");
  scenario.mutable_goal_defending()->mutable_shot()->set_outcome_rule(rule);
  const std::unique_ptr<Network> net = LoadNetwork(SourcePath(network));
  PlayedShots played;
  for (const Shot& shot : shots) {
    sim::SoccerWorld world(PlatformOf(scenario));
    world.AddRobot(DefendingKeeperStart(world.platform()));
    world.AddBall(0, 0, /*sensor=*/false, 0);
    Controller keeper(*net, world, 0, 0);
    ShotPlayer player(world, &keeper, scenario.goal_defending().shot(), 0, played.totals, nullptr);
    player.set_early_stop(early_stop);
    played.outcomes.push_back(player.Play(shot));
  }
  return played;
}

// A shot that glances off the still keeper's north-east corner and goes on into the goal:
// the thesis calls it a save, the strict rule a goal.
TEST(OutcomeRuleTest, ATouchFollowedByAGoalIsAGoalOnlyUnderStrict) {
  const std::vector<Shot> glancing = {{-600, 58, -1200, 0}};
  const PlayedShots thesis = PlayDefending("configs/networks/still_keeper.textproto", glancing,
                                           pb::ShotDistribution::THESIS);
  const PlayedShots strict = PlayDefending("configs/networks/still_keeper.textproto", glancing,
                                           pb::ShotDistribution::STRICT);
  EXPECT_EQ(thesis.outcomes[0], ShotOutcome::kSave);
  EXPECT_EQ(strict.outcomes[0], ShotOutcome::kGoal);
  EXPECT_EQ(strict.totals.touched_then_scored, 1);
  EXPECT_FALSE(thesis.totals.touched_then_scored_measured);
  EXPECT_LT(thesis.totals.iterations, strict.totals.iterations);
}

// The early stop settles a shot only when the ball cannot score any more: every shot's
// outcome is the one it has when run to its time limit, for keepers that touch in many ways.
TEST(OutcomeRuleTest, EarlyStopNeverChangesAnOutcome) {
  pb::Scenario scenario = Scenario("goal_defending");
  const std::vector<Shot> shots = DrawShots(scenario.goal_defending().shot(), 75, Random::Derive(11, kShotStream));
  int touched_then_scored = 0;
  for (const char* network : {"configs/networks/pong_keeper.textproto", "configs/networks/still_keeper.textproto",
                              "configs/thesis/appendix_c_goal_defending.xml",
                              "configs/networks/appendix_d_reduced.textproto"}) {
    SCOPED_TRACE(network);
    const PlayedShots stopped = PlayDefending(network, shots, pb::ShotDistribution::STRICT);
    const PlayedShots full = PlayDefending(network, shots, pb::ShotDistribution::STRICT, /*early_stop=*/false);
    EXPECT_EQ(stopped.outcomes, full.outcomes);
    EXPECT_EQ(stopped.totals.touched_then_scored, full.totals.touched_then_scored);
    // Strict turns THESIS saves into goals, nothing else.
    const PlayedShots thesis = PlayDefending(network, shots, pb::ShotDistribution::THESIS);
    EXPECT_EQ(thesis.totals.saves - stopped.totals.touched_then_scored, stopped.totals.saves);
    touched_then_scored += stopped.totals.touched_then_scored;
  }
  EXPECT_GT(touched_then_scored, 0);   // the comparison saw touches that scored
}

// touched_then_scored is measured under STRICT only (ShotPlayer says why).
TEST(OutcomeRuleTest, KeeperReportsTouchedThenScoredUnderStrictOnly) {
  const Evaluation thesis = Eval("configs/networks/pong_keeper.textproto", Scenario("goal_keeper_thesis", 30));
  const Evaluation strict = Eval("configs/networks/pong_keeper.textproto", Scenario("goal_keeper_thesis_strict", 30));
  EXPECT_EQ(thesis.metrics.count("touched_then_scored"), 0u);
  EXPECT_EQ(strict.metrics.count("touched_then_scored"), 1u);
  EXPECT_EQ(Eval("configs/networks/pong_keeper.textproto", Scenario("goal_defending_strict", 30)).metrics.count("touched_then_scored"), 1u);
}

TEST(ScenariosTest, FuzzyEngineAloneReachesTheBallFromMostStarts) {
  const Evaluation fuzzy = Eval("configs/networks/fuzzy_pursuit.textproto", Scenario("target_pursuit"));
  EXPECT_GT(fuzzy.metrics.at("reached_share"), 0.5);    // measured 0.625: not when it starts facing away
  const Evaluation cgnp = Eval("configs/thesis/appendix_a_target_pursuit.xml", Scenario("target_pursuit"));
  EXPECT_GT(cgnp.metrics.at("reached_share"), 0.95);    // measured 1.0: it spins towards the ball first
  EXPECT_GT(cgnp.fitness, fuzzy.fitness);                // as in Section 7.1.4
}

TEST(ScenariosTest, AppendixBTurnsRobotsToFaceTheBall) {
  const Evaluation b = Eval("configs/thesis/appendix_b_target_rotation.xml", Scenario("target_rotation"));
  EXPECT_LT(b.metrics.at("final_abs_angle_deg_mean"), 5.0);   // measured 1.3 degrees
  const Evaluation still = Eval("configs/networks/still_keeper.textproto", Scenario("target_rotation"));
  EXPECT_GT(still.metrics.at("final_abs_angle_deg_mean"), 60.0);   // random headings: about 90
  EXPECT_GT(b.fitness, 4 * still.fitness);
}

TEST(ScenariosTest, KeeperScenarioDisplacesAndCountsRecoveries) {
  const Evaluation e = Eval("configs/networks/pong_keeper.textproto", Scenario("goal_keeper", 200), 3);
  EXPECT_GT(e.metrics.at("displacements"), 0);
  EXPECT_LE(e.metrics.at("recoveries"), e.metrics.at("displacements"));
  EXPECT_EQ(e.metrics.at("saves") + e.metrics.at("goals") + e.metrics.at("timeouts"), 200);
  EXPECT_GT(e.metrics.at("time_in_front_s"), 0);
}

// goal_keeper.goal_penalty charges each goal in place of Eq. 7.4's 40; unset, the thesis's.
TEST(ScenariosTest, TheKeepersGoalPenaltyChargesEachGoal) {
  const pb::Scenario thesis = Scenario("goal_keeper", 100);
  pb::Scenario charged = thesis;
  charged.mutable_goal_keeper()->set_goal_penalty(200);
  pb::Scenario forty = thesis;
  forty.mutable_goal_keeper()->set_goal_penalty(40);
  const std::string network = "configs/networks/pong_keeper.textproto";
  const Evaluation a = Eval(network, thesis, 3), b = Eval(network, charged, 3);
  ASSERT_GT(a.metrics.at("goals"), 0);
  EXPECT_EQ(a.metrics, b.metrics);
  EXPECT_NEAR(1000 / b.fitness - 1000 / a.fitness, 160 * a.metrics.at("goals"), 1e-6);
  EXPECT_EQ(Eval(network, forty, 3).fitness, a.fitness);
}

TEST(ScenariosTest, ADisplacedKeeperIsBackInGoalOnlyAcrossTheGoalMouth) {
  const double line_x = sim::field::kKeeperLineX;
  EXPECT_TRUE(KeeperBackInGoal(sim::Pose{line_x + 30, 150, 100}, line_x, 40, 15));
  EXPECT_FALSE(KeeperBackInGoal(sim::Pose{line_x + 50, 150, 90}, line_x, 40, 15));   // too far out
  EXPECT_FALSE(KeeperBackInGoal(sim::Pose{line_x, 150, 110}, line_x, 40, 15));       // turned
  // On the line's extension beyond the mouth: not in goal, however far the platform's
  // keeper line reaches.
  EXPECT_FALSE(KeeperBackInGoal(sim::Pose{line_x, sim::field::kGoalHalfMouth + 60, 90}, line_x, 40, 15));
}

TEST(ScenariosTest, EvaluationIsAPureFunction) {
  const pb::Scenario scenario = Scenario("goal_defending", 100);
  auto network = LoadNetwork(SourcePath("configs/thesis/appendix_c_goal_defending.xml"));
  const Evaluation first = Evaluate(network.get(), scenario, 11);
  Evaluation in_threads[2];
  std::thread a([&] { in_threads[0] = Evaluate(network.get(), scenario, 11); });
  std::thread b([&] { in_threads[1] = Evaluate(network.get(), scenario, 11); });
  a.join();
  b.join();
  for (const Evaluation& other : in_threads) {
    EXPECT_EQ(other.fitness, first.fitness);
    EXPECT_EQ(other.metrics, first.metrics);
  }
}

TEST(ScenariosTest, SeedsChooseTheShots) {
  const pb::ShotDistribution d = Scenario("goal_defending").goal_defending().shot();
  const auto a = DrawShots(d, 50, 1), b = DrawShots(d, 50, 1), c = DrawShots(d, 50, 2);
  for (int i = 0; i < 50; ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].vy, b[i].vy);
    EXPECT_NE(a[i].x, c[i].x);
    EXPECT_GE(a[i].x, -1100 + 400);
    EXPECT_LE(a[i].x, -1100 + 1500);
    EXPECT_LT(a[i].vx, 0);
  }
  const pb::Scenario scenario = Scenario("goal_defending", 100);
  EXPECT_NE(Eval("configs/networks/still_keeper.textproto", scenario, 1).metrics,
            Eval("configs/networks/still_keeper.textproto", scenario, 2).metrics);
}

TEST(ScenariosTest, OtherPursuitSeedsJitterTheStarts) {
  const pb::Scenario scenario = Scenario("target_pursuit");
  const Evaluation grid = Eval("configs/thesis/appendix_a_target_pursuit.xml", scenario, 0);
  const Evaluation held_out = Eval("configs/thesis/appendix_a_target_pursuit.xml", scenario, 5);
  EXPECT_NE(grid.fitness, held_out.fitness);
  EXPECT_EQ(held_out.metrics.at("runs"), 480);
}

// goal_defending.start_spread: each shot's start moves within the spread, from draws of its
// own; without one every start is the thesis's.
TEST(DefendingStartSpreadTest, StartsStayWithinTheSpreadAndFillIt) {
  const pb::Scenario spread = Scenario("goal_defending_spread", 400);
  const pb::StartSpread& s = spread.goal_defending().start_spread();
  const sim::Pose nominal = DefendingKeeperStart(PlatformOf(spread));
  double widest[3] = {0, 0, 0};
  for (const sim::Pose& start : DefendingKeeperStarts(spread, 5)) {
    const double off[3] = {std::abs(start.x_mm - nominal.x_mm), std::abs(start.y_mm - nominal.y_mm),
                           std::abs(start.heading_deg - nominal.heading_deg)};
    EXPECT_LE(off[0], s.across_mm());
    EXPECT_LE(off[1], s.along_mm());
    EXPECT_LE(off[2], s.heading_deg());
    for (int i = 0; i < 3; ++i) widest[i] = std::max(widest[i], off[i]);
  }
  EXPECT_GT(widest[0], 0.9 * s.across_mm());
  EXPECT_GT(widest[1], 0.9 * s.along_mm());
  EXPECT_GT(widest[2], 0.9 * s.heading_deg());
  for (const sim::Pose& start : DefendingKeeperStarts(Scenario("goal_defending", 50), 5)) {
    EXPECT_EQ(start.x_mm, nominal.x_mm);
    EXPECT_EQ(start.y_mm, nominal.y_mm);
    EXPECT_EQ(start.heading_deg, nominal.heading_deg);
  }
}

TEST(DefendingStartSpreadTest, AZeroSpreadIsTheThesisScenario) {
  pb::Scenario zero = Scenario("goal_defending_spread", 100);
  zero.mutable_goal_defending()->clear_start_spread();
  *zero.mutable_goal_defending()->mutable_start_spread() = pb::StartSpread();
  const pb::Scenario thesis = Scenario("goal_defending", 100);
  const Evaluation a = Eval("configs/networks/goal_defending.textproto", zero, 9);
  const Evaluation b = Eval("configs/networks/goal_defending.textproto", thesis, 9);
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_EQ(a.metrics, b.metrics);
  EXPECT_NE(Eval("configs/networks/goal_defending.textproto", Scenario("goal_defending_spread", 100), 9).metrics,
            b.metrics);
}

// Why the defending stage trains with the spread: a template that cuts "is the interception
// point behind?" at 15 degrees instead of 90 plays the thesis's single start the same, but
// not starts off the line or turned, as a keeper hands them over.
TEST(DefendingStartSpreadTest, TheSpreadTellsAFragileJudgementFromASoundOne) {
  const std::string file = SourcePath("configs/networks/goal_defending.textproto");
  const std::unique_ptr<Network> sound = LoadNetwork(file);
  pb::Network definition = ReadNetworkFile(file);
  ASSERT_EQ(definition.nodes(2).if_statement().variable(), "RobotLeftGoalInterceptAbsAngle");
  definition.mutable_nodes(2)->mutable_if_statement()->set_compare(15);
  const std::unique_ptr<Network> fragile = BuildNetwork(definition, BuildContext{});
  const pb::Scenario thesis = Scenario("goal_defending", 300), spread = Scenario("goal_defending_spread", 300);
  const auto saves = [](const Network& n, const pb::Scenario& s) {
    return Evaluate(&n, s, 4).Metric(shot_metric::kSaveRate);
  };
  EXPECT_NEAR(saves(*fragile, thesis), saves(*sound, thesis), 0.01);
  EXPECT_LT(saves(*fragile, spread), saves(*sound, spread) - 0.05);
}

}  // namespace
}  // namespace cgnp

namespace cgnp {
namespace {

// goal_keeper.episode_shots: the keeper starts afresh every N shots. The thesis's keeper,
// never reset, gets stuck early on seed 23 and misses almost every shot after (1.5% saves);
// in episodes of 200 shots the other four starts play on their own (77.2%).
TEST(KeeperEpisodesTest, AKeeperStuckInOneEpisodeStillPlaysTheOthers) {
  pb::Scenario one = Scenario("goal_keeper_thesis", 1000);
  pb::Scenario five = one;
  five.mutable_goal_keeper()->set_episode_shots(200);
  const std::string network = "configs/networks/appendix_d_reduced.textproto";
  const double stuck = Eval(network, one, 23).Metric(shot_metric::kSaveRate);
  const double episodes = Eval(network, five, 23).Metric(shot_metric::kSaveRate);
  EXPECT_LT(stuck, 0.1);
  EXPECT_GT(episodes, stuck + 0.5);
  // One episode of every shot is the default.
  pb::Scenario whole = one;
  whole.mutable_goal_keeper()->set_episode_shots(1000);
  EXPECT_EQ(Eval(network, whole, 23).fitness, Eval(network, one, 23).fitness);
}

TEST(KeeperEpisodesTest, EpisodeZeroStartsWhereTheKeeperAlwaysStarted) {
  const sim::Pose first = KeeperEpisodeStart(17, 0), start = KeeperStart(17);
  EXPECT_EQ(first.x_mm, start.x_mm);
  EXPECT_EQ(first.heading_deg, start.heading_deg);
  const sim::Pose second = KeeperEpisodeStart(17, 1), third = KeeperEpisodeStart(17, 2);
  EXPECT_NE(second.x_mm, third.x_mm);
  EXPECT_LT(second.x_mm, -sim::field::kHalfLength / 2 + 1e-9);   // in the left quarter
}

// The registry's handles for --shots and calibrate's --shot: both on every scenario with
// shots, neither elsewhere, and each reaching its own scenario's message.
TEST(ScenariosTest, TheShotScenariosGiveTheirShotsAndShotDistributionToTheFlags) {
  for (const ScenarioType* type : ScenarioTypes())
    EXPECT_EQ(static_cast<bool>(type->set_shots), static_cast<bool>(type->mutable_shot)) << type->name;
  for (const char* name : {"goal_defending", "goal_keeper", "target_pursuit", "target_rotation"}) {
    pb::Scenario s = Scenario(name);
    const ScenarioType* type = FindScenarioType(s.kind_case());
    ASSERT_NE(type, nullptr) << name;
    const bool shots = s.has_goal_defending() || s.has_goal_keeper();
    EXPECT_EQ(static_cast<bool>(type->mutable_shot), shots) << name;
    if (!shots) continue;
    type->set_shots(s, 17);
    type->mutable_shot(s)->set_max_speed_mm_s(777);
    const auto& kind = s.has_goal_defending() ? s.goal_defending().shot() : s.goal_keeper().shot();
    EXPECT_EQ(kind.max_speed_mm_s(), 777) << name;
    EXPECT_EQ(s.has_goal_defending() ? s.goal_defending().shots() : s.goal_keeper().shots(), 17) << name;
  }
}

}  // namespace
}  // namespace cgnp
