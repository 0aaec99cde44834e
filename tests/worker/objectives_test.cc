// Equations 7.1-7.4 against figures worked by hand.
#include "scenarios/objectives.h"

#include <gtest/gtest.h>

namespace cgnp {
namespace {

TEST(ObjectivesTest, PursuitWorstFitnessIsOneOver11_34) {
  const PursuitScore worst = ScorePursuit({PursuitRobot{1, 1, 1, 1}, PursuitRobot{1, 1, 1, 1}});
  EXPECT_NEAR(worst.fitness, 1 / 11.34, 1e-12);
  EXPECT_NEAR(worst.worst_robot, 6.3, 1e-12);
}

TEST(ObjectivesTest, PursuitAveragesOverRobotsAndPunishesTheWorst) {
  // Robot sums: 1.8 x 0.5 = 0.9 and 0.5 x 1 = 0.5 -> mean 0.7, worst 0.9.
  const PursuitScore s = ScorePursuit({PursuitRobot{0.5, 0, 0, 0}, PursuitRobot{0, 1, 0, 0}});
  EXPECT_NEAR(s.fitness, 1 / (0.7 + 0.8 * 0.9), 1e-12);
  EXPECT_NEAR(s.collision_iteration, 0.25, 1e-12);
}

TEST(ObjectivesTest, RotationWorstFitnessIsOneEighth) {
  EXPECT_NEAR(ScoreRotation({RotationRobot{1, 1}}).fitness, 1.0 / 8, 1e-12);
  const RotationScore s = ScoreRotation({RotationRobot{0.1, 0.2}, RotationRobot{0.3, 0}});
  // 3 x 0.2 + 0.1 + max(0.5, 0.9)
  EXPECT_NEAR(s.fitness, 1 / (0.6 + 0.1 + 0.9), 1e-12);
}

TEST(ObjectivesTest, GoalDefendingFollowsEquation7_3) {
  ShotTotals t;
  t.goals = 9;
  t.saved_distance_sum_mm = 60000;
  t.iterations = 100;
  t.intercept_distance_sum_mm = 7000;   // mean 70 mm
  EXPECT_NEAR(ScoreGoalDefending(t), 1000 / (360 + 2400 + 1400.0), 1e-12);
}

TEST(ObjectivesTest, GoalKeeperFollowsEquation7_4WithThePenalty) {
  ShotTotals t;
  t.goals = 10;
  t.saved_distance_sum_mm = 50000;
  t.iterations = 10;
  t.intercept_distance_sum_mm = 500;    // mean 50
  t.line_distance_sum_mm = 200;         // mean 20, x 2.5 = 50
  t.north_angle_sum_deg = 100;          // mean 10
  t.seconds_in_goal = 2;
  EXPECT_NEAR(ScoreGoalKeeper(t), 1000 / (400 + 2000 + 20 * 110.0), 1e-12);
  EXPECT_NEAR(ScoreGoalKeeper(t, {40, 100, 0, 0}), 1000 / (400 + 2000 + 20 * 110.0 + 200), 1e-12);
  EXPECT_NEAR(ScoreGoalKeeper(t, {40, 100, 40, 3}), 1000 / (400 + 2000 + 20 * 110.0 + 200 + 120), 1e-12);
  // goal_keeper.goal_penalty in place of the thesis's 40 per goal.
  EXPECT_NEAR(ScoreGoalKeeper(t, {200, 0, 0, 0}), 1000 / (2000 + 2000 + 20 * 110.0), 1e-12);
}

}  // namespace
}  // namespace cgnp
