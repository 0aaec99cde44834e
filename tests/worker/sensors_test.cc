// The environment variables a robot sees (README, "Environment variables").
#include "sim/sensors.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sim/geometry.h"

namespace cgnp::sim {
namespace {

using sensing::AngleTo;
using sensing::Interception;
using sensing::NormalizeDegrees;

TEST(SensorsTest, RegistryOrderMatchesTheIds) {
  EXPECT_EQ(Variable(var::kTargetAngle).name, "TargetAngle");
  EXPECT_EQ(Variable(var::kAbsTargetAngle).name, "AbsTargetAngle");
  EXPECT_EQ(Variable(var::kTargetDistance).name, "TargetDistance");
  EXPECT_EQ(Variable(var::kAbsRobotNorthAngle).name, "AbsRobotNorthAngle");
  EXPECT_EQ(Variable(var::kRobotLeftGoalDistance).name, "RobotLeftGoalDistance");
  EXPECT_EQ(Variable(var::kLeftGoalInterceptDistance).name, "LeftGoalInterceptDistance");
  EXPECT_EQ(Variable(var::kRobotLeftGoalInterceptAbsAngle).name, "RobotLeftGoalInterceptAbsAngle");
  EXPECT_EQ(Variable(var::kRobotLineCentreDistance).name, "RobotLineCentreDistance");
  EXPECT_EQ(Variable(var::kBallLineTime).name, "BallLineTime");
  EXPECT_EQ(Variables().size(), 9u);
}

TEST(SensorsTest, TheLinesMiddleAndTheBallsTimeToReachTheLine) {
  SoccerWorld world(PlatformSettings{});
  const double line_x = sensing::KeeperLineX(world.platform());
  world.AddRobot(Pose{line_x + 300, 400, 90});
  world.AddBall(line_x + 1500, 0, /*sensor=*/false, 0);
  const RobotEnvironment env(world, 0, 0);
  EXPECT_NEAR(env.Read(var::kRobotLineCentreDistance, pb::TARGET_BALL), 500, 1e-3);
  EXPECT_NEAR(env.Read(var::kTargetDistance, pb::TARGET_LINE_CENTRE), 500, 1e-3);
  EXPECT_NEAR(env.Read(var::kTargetAngle, pb::TARGET_LINE_CENTRE), -180 + 36.8699, 1e-3);  // behind, on the left
  EXPECT_EQ(env.Read(var::kBallLineTime, pb::TARGET_BALL), sensing::kNeverReachesLine);    // a still ball

  world.ball(0).SetLinearVelocity(ToUnits(-1000, 300));   // 1.5 s from the line at 1 m/s towards it
  EXPECT_NEAR(env.Read(var::kBallLineTime, pb::TARGET_BALL), 1.5, 1e-3);
  world.ball(0).SetLinearVelocity(ToUnits(-100, 0));      // 15 s away: capped
  EXPECT_EQ(env.Read(var::kBallLineTime, pb::TARGET_BALL), sensing::kNeverReachesLine);
  world.ball(0).SetLinearVelocity(ToUnits(1000, 0));      // moving away
  EXPECT_EQ(env.Read(var::kBallLineTime, pb::TARGET_BALL), sensing::kNeverReachesLine);
}

TEST(SensorsTest, AnglesAreNormalisedToTheHalfOpenCircle) {
  EXPECT_EQ(NormalizeDegrees(180), 180);
  EXPECT_EQ(NormalizeDegrees(-180), 180);
  EXPECT_EQ(NormalizeDegrees(540), 180);
  EXPECT_EQ(NormalizeDegrees(-90), -90);
  EXPECT_EQ(NormalizeDegrees(270), -90);
}

TEST(SensorsTest, TargetAngleIsPositiveForATargetOnTheRight) {
  const Pose facing_north{0, 0, 90};
  EXPECT_NEAR(AngleTo(facing_north, Point{100, 0}), 90, 1e-9);    // east is on the right
  EXPECT_NEAR(AngleTo(facing_north, Point{-100, 0}), -90, 1e-9);
  EXPECT_NEAR(AngleTo(facing_north, Point{0, 100}), 0, 1e-9);
  EXPECT_NEAR(AngleTo(facing_north, Point{0, -100}), 180, 1e-9);
  EXPECT_NEAR(AngleTo(Pose{0, 0, 0}, Point{100, -100}), 45, 1e-9);
}

TEST(SensorsTest, InterceptionFollowsTheBallsPath) {
  // Heading for the line: where the path crosses it.
  const Point crossing = Interception(Point{0, 0}, Point{-1000, -100});
  EXPECT_DOUBLE_EQ(crossing.x, field::kKeeperLineX);
  EXPECT_NEAR(crossing.y, -0.1 * (0 - field::kKeeperLineX), 1e-9);
  // Beyond the line's ends: clamped to them.
  EXPECT_DOUBLE_EQ(Interception(Point{0, 0}, Point{-1000, 1000}).y, field::kKeeperLineHalfLength);
  // Moving away: level with the ball.
  EXPECT_DOUBLE_EQ(Interception(Point{0, 50}, Point{1000, 500}).y, 50);
}

TEST(SensorsTest, TheInterceptionPointMayLieBeyondTheLinesEndsWhereThePlatformSays) {
  // A ball 600 mm in front of the line, heading for it at 1:2: it crosses 300 mm north.
  const Point ball{field::kKeeperLineX + 600, 0}, velocity{-1000, 500};
  EXPECT_DOUBLE_EQ(Interception(ball, velocity).y, field::kKeeperLineHalfLength);
  EXPECT_NEAR(Interception(ball, velocity, field::kKeeperLineX, 400).y, 300, 1e-9);
  EXPECT_DOUBLE_EQ(Interception(ball, velocity, field::kKeeperLineX, 250).y, 250);

  // The robot's variables follow the setting: a keeper on the line's north end.
  for (const double half_length : {200.0, 400.0}) {
    PlatformSettings platform;
    platform.keeper_line_half_length_mm = half_length;
    SoccerWorld world(platform);
    world.AddRobot(Pose{field::kKeeperLineX, 200, 90});
    world.AddBall(ball.x, ball.y, /*sensor=*/false, 0);   // a moving ball
    world.ball(0).SetLinearVelocity(ToUnits(velocity.x, velocity.y));
    const RobotEnvironment env(world, 0, 0);
    EXPECT_NEAR(env.Read(var::kLeftGoalInterceptDistance, pb::TARGET_BALL), half_length == 200 ? 0 : 100, 1e-3)
        << "half length " << half_length;
  }
}

TEST(SensorsTest, AnInterceptLeadTakesTheCrossingInFrontOfTheLine) {
  // A ball 600 mm in front of the line, heading for it at 1:2 (north 0.5 mm per mm it
  // comes closer): crossing the line 300 mm north, a plane 30 mm in front of it 285 mm north.
  const Point ball{field::kKeeperLineX + 600, 0}, velocity{-1000, 500};
  EXPECT_NEAR(Interception(ball, velocity, field::kKeeperLineX, 400, 30).y, 285, 1e-9);
  EXPECT_DOUBLE_EQ(Interception(ball, velocity, field::kKeeperLineX, 400, 30).x, field::kKeeperLineX);

  // The robot's variables follow the platform's lead: a keeper on the line 285 mm north is
  // on the point with a 30 mm lead and 15 mm short of it without.
  for (const double lead : {0.0, 30.0}) {
    PlatformSettings platform;
    platform.keeper_line_half_length_mm = 400;
    platform.intercept_lead_mm = lead;
    SoccerWorld world(platform);
    world.AddRobot(Pose{field::kKeeperLineX, 285, 90});
    world.AddBall(ball.x, ball.y, /*sensor=*/false, 0);
    world.ball(0).SetLinearVelocity(ToUnits(velocity.x, velocity.y));
    const RobotEnvironment env(world, 0, 0);
    EXPECT_NEAR(env.Read(var::kLeftGoalInterceptDistance, pb::TARGET_BALL), lead == 0 ? 15 : 0, 1e-3) << "lead " << lead;
  }
}

TEST(SensorsTest, AnInterceptReachLetsACrossingLieBeyondTheLinesEnd) {
  // A ball 600 mm in front of the line heading for it at 1:2 crosses it 300 mm north, beyond
  // the default line's end (200). With a reach of 250 the point is taken 250 north; the line
  // itself stays 200 long, and so does the point level with a ball that does not head for it.
  struct Ball { Point position, velocity; };
  const Ball heading{{field::kKeeperLineX + 600, 0}, {-1000, 500}};
  const Ball away{{field::kKeeperLineX + 600, 350}, {1000, 0}};
  const Pose at_250{field::kKeeperLineX, 250, 90};
  const auto read = [&](double reach, const Ball& ball, int variable) {
    PlatformSettings platform;
    platform.intercept_reach_mm = reach;
    SoccerWorld world(platform);
    world.AddRobot(at_250);
    world.AddBall(ball.position.x, ball.position.y, /*sensor=*/false, 0);
    world.ball(0).SetLinearVelocity(ToUnits(ball.velocity.x, ball.velocity.y));
    return RobotEnvironment(world, 0, 0).Read(variable, pb::TARGET_BALL);
  };
  EXPECT_NEAR(read(0, heading, var::kLeftGoalInterceptDistance), 50, 1e-3);
  EXPECT_NEAR(read(250, heading, var::kLeftGoalInterceptDistance), 0, 1e-3);
  EXPECT_NEAR(read(250, heading, var::kRobotLeftGoalDistance), 50, 1e-3);
  // A ball 350 mm north going away: the point level with it is clamped to the line's 200.
  EXPECT_NEAR(read(250, away, var::kLeftGoalInterceptDistance), 50, 1e-3);
}

TEST(SensorsTest, TheKeeperLineReachesAsFarAsThePlatformSays) {
  EXPECT_DOUBLE_EQ(sensing::NearestKeeperLinePoint(Point{0, 350}).y, field::kKeeperLineHalfLength);
  EXPECT_DOUBLE_EQ(sensing::NearestKeeperLinePoint(Point{0, 350}, field::kKeeperLineX, 400).y, 350);

  // A keeper on the line 300 mm north of the centre: off the line's end at 200, on it at 400.
  for (const double half_length : {200.0, 400.0}) {
    PlatformSettings platform;
    platform.keeper_line_half_length_mm = half_length;
    SoccerWorld world(platform);
    world.AddRobot(Pose{field::kKeeperLineX, 300, 90});
    world.AddBall(0, 0, /*sensor=*/false, 0);
    const RobotEnvironment env(world, 0, 0);
    const double expected = half_length == 200 ? 100 : 0;
    EXPECT_NEAR(env.Read(var::kRobotLeftGoalDistance, pb::TARGET_BALL), expected, 1e-3) << "half length " << half_length;
    EXPECT_NEAR(env.Read(var::kTargetDistance, pb::TARGET_KEEPER_LINE), expected, 1e-3) << "half length " << half_length;
  }
}

TEST(SensorsTest, RobotEnvironmentReadsTheWorld) {
  SoccerWorld world(PlatformSettings{});
  world.AddRobot(Pose{field::kKeeperLineX + 100, 0, 90});
  world.AddBall(field::kKeeperLineX + 100 + 300, 400, true, 0);
  const RobotEnvironment env(world, 0, 0);
  EXPECT_NEAR(env.Read(var::kTargetDistance, pb::TARGET_BALL), 500, 1e-3);
  EXPECT_NEAR(env.Read(var::kTargetAngle, pb::TARGET_BALL), 36.8699, 1e-3);   // atan(300/400)
  EXPECT_NEAR(env.Read(var::kAbsRobotNorthAngle, pb::TARGET_BALL), 0, 1e-3);
  EXPECT_NEAR(env.Read(var::kRobotLeftGoalDistance, pb::TARGET_BALL), 100, 1e-3);
  // Re-bound targets: the keeper line is straight to the robot's left, north straight ahead.
  EXPECT_NEAR(env.Read(var::kTargetAngle, pb::TARGET_KEEPER_LINE), -90, 1e-3);
  EXPECT_NEAR(env.Read(var::kTargetDistance, pb::TARGET_KEEPER_LINE), 100, 1e-3);
  EXPECT_NEAR(env.Read(var::kTargetAngle, pb::TARGET_NORTH), 0, 1e-3);
  EXPECT_NEAR(env.Read(var::kTargetDistance, pb::TARGET_NORTH), field::kHalfWidth, 1e-3);
  // A still ball: the interception point is level with it, clamped to the line.
  EXPECT_NEAR(env.Read(var::kLeftGoalInterceptDistance, pb::TARGET_BALL), std::hypot(100.0, 200.0), 1e-3);
  // The point (line x, 200) is 100 mm west and 200 mm north: atan(100/200) to the left.
  EXPECT_NEAR(env.Read(var::kRobotLeftGoalInterceptAbsAngle, pb::TARGET_BALL),
              std::atan2(100.0, 200.0) * 180 / M_PI, 1e-3);
}

// While the ball does not head for the line, the interception point is the platform's choice:
// level with the ball (the default), the robot's own point, none, or the line's centre.
TEST(SensorsTest, AStillBallsInterceptionPointIsThePlatformsDefinition) {
  using I = PlatformSettings::Interception;
  const Pose keeper{field::kKeeperLineX, -150, 90};   // on the line, 150 mm south of its centre
  const Point ball{0, 120};                              // still, north of the centre
  struct Case { I definition; double expected_distance; };
  for (const Case& c : {Case{I::kBallLevel, 270}, Case{I::kRobotPoint, 0}, Case{I::kLineCentre, 150}}) {
    PlatformSettings platform;
    platform.interception = c.definition;
    SoccerWorld world(platform);
    world.AddRobot(keeper);
    world.AddBall(ball.x, ball.y, /*sensor=*/false, 0);
    const RobotEnvironment env(world, 0, 0);
    EXPECT_NEAR(env.Read(var::kLeftGoalInterceptDistance, pb::TARGET_BALL), c.expected_distance, 1e-3)
        << "definition " << static_cast<int>(c.definition);
  }
  PlatformSettings undefined;
  undefined.interception = I::kUndefined;
  SoccerWorld world(undefined);
  world.AddRobot(keeper);
  world.AddBall(ball.x, ball.y, /*sensor=*/false, 0);
  EXPECT_TRUE(std::isnan(RobotEnvironment(world, 0, 0).Read(var::kLeftGoalInterceptDistance, pb::TARGET_BALL)));
}

}  // namespace
}  // namespace cgnp::sim
