// Unit tests of "what training added" (coordinator/report/training_added.h): final minus each
// other controller on the stage's main held-out figure, and how the differences are printed.
#include "report/training_added.h"

#include <gtest/gtest.h>

namespace {

using cgnp::report::MainFigure;
using cgnp::report::MainFigureOf;
using cgnp::report::SignedDifference;
using cgnp::report::WhatTrainingAdded;

// A scenario of one kind, its fields unset: what MainFigureOf reads is the kind.
template <typename Kind>
cgnp::pb::Scenario ScenarioOf(Kind* (cgnp::pb::Scenario::*mutable_kind)()) {
  cgnp::pb::Scenario scenario;
  (scenario.*mutable_kind)();
  return scenario;
}
const cgnp::pb::Scenario kDefending = ScenarioOf(&cgnp::pb::Scenario::mutable_goal_defending);
const cgnp::pb::Scenario kKeeper = ScenarioOf(&cgnp::pb::Scenario::mutable_goal_keeper);
const cgnp::pb::Scenario kPursuit = ScenarioOf(&cgnp::pb::Scenario::mutable_target_pursuit);
const cgnp::pb::Scenario kRotation = ScenarioOf(&cgnp::pb::Scenario::mutable_target_rotation);

const nlohmann::json kHeldout = {
    {"stage", "defending"},
    {"template", {{"fitness", 0.20}, {"save_rate", 0.951}}},
    {"gen0_best", {{"fitness", 0.21}, {"save_rate", 0.955}}},
    {"ga_best", {{"fitness", 0.23}, {"save_rate", 0.972}}},
    {"trained", {{"fitness", 0.24}, {"save_rate", 0.968}}},
    {"pong_keeper", {{"fitness", 0.10}, {"save_rate", 0.990}}},
    {"still_keeper", {{"fitness", -3.0}, {"save_rate", 0.301}}}};

TEST(TrainingAddedTest, GoalStagesCompareSaveRatesAndOtherStagesFitness) {
  EXPECT_EQ(MainFigureOf(kDefending).metric, "save_rate");
  EXPECT_TRUE(MainFigureOf(kKeeper).rate);
  EXPECT_EQ(MainFigureOf(kPursuit).metric, "fitness");
  EXPECT_FALSE(MainFigureOf(kRotation).rate);
}

TEST(TrainingAddedTest, FinalMinusEachControllerInTheOrderGivenSkippingAbsentOnes) {
  const auto gains = WhatTrainingAdded(kHeldout, MainFigureOf(kDefending),
                                       {"template", "gen0_best", "ga_best", "absent", "pong_keeper", "still_keeper"});
  ASSERT_EQ(gains.size(), 5u);
  const std::vector<std::pair<std::string, double>> expected = {
      {"template", 0.017}, {"gen0_best", 0.013}, {"ga_best", -0.004}, {"pong_keeper", -0.022}, {"still_keeper", 0.667}};
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(gains[i].key, expected[i].first);
    EXPECT_NEAR(gains[i].difference, expected[i].second, 1e-12) << expected[i].first;
  }
  const auto fitness = WhatTrainingAdded(kHeldout, MainFigureOf(kPursuit), {"template"});
  ASSERT_EQ(fitness.size(), 1u);
  EXPECT_NEAR(fitness[0].difference, 0.04, 1e-12);
  EXPECT_TRUE(WhatTrainingAdded({{"template", {{"fitness", 1}}}}, MainFigureOf(kPursuit), {"template"}).empty());
}

TEST(TrainingAddedTest, DifferencesAreSignedInPercentagePointsOrFitness) {
  const MainFigure rate{"save_rate", true}, fitness{"fitness", false};
  EXPECT_EQ(SignedDifference(0.017, rate), "+1.7 pp");
  EXPECT_EQ(SignedDifference(-0.004, rate), "\u22120.4 pp");
  EXPECT_EQ(SignedDifference(-0.0001, rate), "+0.0 pp");   // rounds to zero: no minus
  EXPECT_EQ(SignedDifference(0.04, fitness), "+0.04");
  EXPECT_EQ(SignedDifference(-0.001234, fitness), "\u22120.00123");
}

}  // namespace
