// Unit tests of the held-out scenario (coordinator/report/heldout.h): every stage is judged
// on the same shots and, for the keepers, the same episodes, however it trained.
#include "report/heldout.h"

#include <gtest/gtest.h>

namespace {

using cgnp::report::HeldoutScenario;
using cgnp::report::kHeldoutEpisodeShots;
using cgnp::report::kHeldoutShots;

TEST(HeldoutScenarioTest, KeepersAreJudgedInTheSameEpisodesWhateverTheyTrainedIn) {
  for (int trained_in : {0, 100, 1000}) {
    cgnp::pb::Scenario trained;
    trained.mutable_goal_keeper()->set_shots(300);
    trained.mutable_goal_keeper()->set_episode_shots(trained_in);
    const cgnp::pb::Scenario heldout = HeldoutScenario(trained, trained);
    EXPECT_EQ(heldout.goal_keeper().shots(), kHeldoutShots) << trained_in;
    EXPECT_EQ(heldout.goal_keeper().episode_shots(), kHeldoutEpisodeShots) << trained_in;
  }
}

TEST(HeldoutScenarioTest, GoalDefendingKeepsItsResetsAndTakesTheHeldoutShots) {
  cgnp::pb::Scenario trained;
  trained.mutable_goal_defending()->set_shots(200);
  trained.mutable_goal_defending()->mutable_start_spread()->set_along_mm(100);
  const cgnp::pb::Scenario heldout = HeldoutScenario(trained, trained);
  EXPECT_EQ(heldout.goal_defending().shots(), kHeldoutShots);
  EXPECT_EQ(heldout.goal_defending().start_spread().along_mm(), 100);
}

// A preset changes how a stage trains, never how it is judged: a keeper trained under the
// thesis's rule by its preset is judged under the stage's own (strict).
TEST(HeldoutScenarioTest, AKeeperIsJudgedUnderItsStagesRuleWhateverRuleItTrainedUnder) {
  using Rule = cgnp::pb::ShotDistribution;
  for (const Rule::OutcomeRule stage_rule : {Rule::STRICT, Rule::THESIS}) {
    cgnp::pb::Scenario stage;
    stage.mutable_goal_keeper()->mutable_shot()->set_outcome_rule(stage_rule);
    cgnp::pb::Scenario trained = stage;
    trained.mutable_goal_keeper()->mutable_shot()->set_outcome_rule(stage_rule == Rule::STRICT ? Rule::THESIS : Rule::STRICT);
    EXPECT_EQ(HeldoutScenario(trained, stage).goal_keeper().shot().outcome_rule(), stage_rule);
  }
}

// Goal Defending judged under STRICT, read under the thesis's rule: every touched shot that
// still ended in the goal is a save there, and nothing else moves.
TEST(UnderThesisRuleTest, TouchedShotsThatScoredBecomeSaves) {
  const nlohmann::json strict = {{"shots", 1000}, {"saves", 979}, {"goals", 21}, {"timeouts", 0},
                                 {"save_rate", 0.979}, {"touched_then_scored", 17}, {"fitness", 0.25}};
  const nlohmann::json thesis = cgnp::report::UnderThesisRule(strict);
  EXPECT_EQ(thesis.at("saves").get<double>(), 996);
  EXPECT_EQ(thesis.at("goals").get<double>(), 4);
  EXPECT_DOUBLE_EQ(thesis.at("save_rate").get<double>(), 0.996);
  EXPECT_EQ(thesis.at("timeouts"), 0);
  EXPECT_EQ(thesis.at("fitness"), 0.25);
  EXPECT_FALSE(thesis.contains("touched_then_scored"));
}

TEST(UnderThesisRuleTest, AResultScoredUnderTheThesissRuleComesBackAsItIs) {
  const nlohmann::json thesis_rule = {{"shots", 1000}, {"saves", 997}, {"goals", 3}, {"save_rate", 0.997}};
  EXPECT_EQ(cgnp::report::UnderThesisRule(thesis_rule), thesis_rule);
}

}  // namespace
