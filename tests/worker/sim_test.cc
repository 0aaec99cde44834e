// The simulated platform's physics: speeds, outlines, friction, calibration.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/shots.h"
#include "sim/ball.h"
#include "sim/field.h"
#include "sim/geometry.h"
#include "sim/world.h"

namespace cgnp::sim {
namespace {

double SpeedMmS(const b2Body& body) { return ToMm(body.GetLinearVelocity().Length()); }

TEST(SimTest, WallIsTwelveShapes) {
  // Figure 5.3: eight rectangles and four triangles.
  int rectangles = 0, triangles = 0;
  for (const Outline& shape : WallShapes()) {
    rectangles += shape.points_mm.size() == 4;
    triangles += shape.points_mm.size() == 3;
  }
  EXPECT_EQ(rectangles, 8);
  EXPECT_EQ(triangles, 4);
}

TEST(SimTest, RobotIsBodyAndTwoScoops) {
  // Main body, then per scoop two prongs and three pocket triangles; all within 75 x 75.
  const auto shapes = RobotShapes();
  ASSERT_EQ(shapes.size(), 11u);
  for (const Outline& shape : shapes)
    for (const b2Vec2& p : shape.points_mm) {
      EXPECT_LE(std::fabs(p.x), robot::kHalfSize + 1e-4);
      EXPECT_LE(std::fabs(p.y), robot::kHalfSize + 1e-4);
    }
}

TEST(SimTest, RobotMassIsThePlatforms) {
  SoccerWorld world(PlatformSettings{});
  world.AddRobot(Pose{0, 0, 0});
  EXPECT_NEAR(world.robot(0).GetMass(), 0.5, 1e-6);
}

TEST(SimTest, RobotReachesItsTopSpeed) {
  PlatformSettings platform;
  SoccerWorld world(platform);
  world.AddRobot(Pose{-900, 0, 0});
  world.SetWheels(0, 1, 1);
  for (int i = 0; i < 60; ++i) world.Step();   // 1 s: from 0 to 1.5 m/s takes 0.25 s
  EXPECT_NEAR(SpeedMmS(world.robot(0)), platform.top_speed_mm_s, 1.0);
  // And at half command, half speed.
  world.SetWheels(0, 0.5, 0.5);
  for (int i = 0; i < 30; ++i) world.Step();
  EXPECT_NEAR(SpeedMmS(world.robot(0)), platform.top_speed_mm_s / 2, 1.0);
}

TEST(SimTest, OppositeWheelsSpinOnTheSpot) {
  SoccerWorld world(PlatformSettings{});
  world.AddRobot(Pose{0, 0, 90});
  world.SetWheels(0, 0.2, -0.2);   // left forward: clockwise
  for (int i = 0; i < 30; ++i) world.Step();
  const Pose pose = PoseOf(world.robot(0));
  EXPECT_LT(pose.heading_deg, 90);
  EXPECT_NEAR(pose.x_mm, 0, 0.5);
  EXPECT_NEAR(pose.y_mm, 0, 0.5);
}

TEST(SimTest, LateralVelocityIsRemoved) {
  SoccerWorld world(PlatformSettings{});
  world.AddRobot(Pose{0, 0, 0});
  world.robot(0).SetLinearVelocity(ToUnits(0, 1000));   // sideways
  world.Step();
  EXPECT_LT(SpeedMmS(world.robot(0)), 1.0);
}

TEST(SimTest, ACoastingRobotStops) {
  SoccerWorld world(PlatformSettings{});
  world.AddRobot(Pose{0, 0, 0});
  world.robot(0).SetLinearVelocity(ToUnits(1000, 0));
  for (int i = 0; i < 60; ++i) world.Step();   // decay rate 2/s and wheels braking to 0
  EXPECT_LT(SpeedMmS(world.robot(0)), 1.0);
}

// The gap between the ball and the drawn outline of what it first touches.
double GapAtFirstContact(double robot_heading, double ball_x, double ball_vx) {
  PlatformSettings platform;
  platform.ball_drag_per_s = 0;   // it must arrive, however slowly
  SoccerWorld world(platform);
  world.AddRobot(Pose{0, 0, robot_heading});
  world.AddBall(ball_x, 0, false, 0);
  PlaceBall(world.ball(0), ball_x, 0, ball_vx, 0);
  for (int i = 0; i < 600 && !world.touched(0); ++i) {
    world.robot(0).SetLinearVelocity(b2Vec2(0, 0));
    world.robot(0).SetAngularVelocity(0);
    world.Step();
  }
  EXPECT_TRUE(world.touched(0));
  // The robot's flat side faces the ball (heading 90: its side is 37.5 mm from its centre).
  return std::fabs(ToMm(world.ball(0).GetPosition().x)) - ball::kRadius - robot::kHalfSize;
}

TEST(SimTest, ContactHappensAtTheDrawnOutline) {
  // Slow approach (30 mm/s: half a millimetre per step) so a step cannot hide the gap.
  const double gap = GapAtFirstContact(90, 200, -30);
  RecordProperty("gap_mm", std::to_string(gap));
  EXPECT_LE(gap, 1.0);
  EXPECT_GE(gap, -1.0);
}

TEST(SimTest, BallBouncesOffTheWallWithItsRestitution) {
  PlatformSettings platform;
  platform.ball_drag_per_s = 0;
  SoccerWorld world(platform);
  world.AddBall(0, 600, false, 0);
  PlaceBall(world.ball(0), 0, 600, 0, 1000);
  for (int i = 0; i < 60; ++i) world.Step();
  const double vy = ToMm(world.ball(0).GetLinearVelocity().y);
  EXPECT_LT(vy, 0);   // bounced
  EXPECT_NEAR(-vy, 900, 30);
}

TEST(SimTest, NothingTunnelsThroughTheWallAtTheFastestShot) {
  SoccerWorld world(PlatformSettings{});
  world.AddBall(0, 0, false, 0);
  PlaceBall(world.ball(0), 0, 0, 0, 5000);
  for (int i = 0; i < 120; ++i) {
    world.Step();
    ASSERT_LT(ToMm(world.ball(0).GetPosition().y), field::kHalfWidth);
  }
}

TEST(SimTest, TheSlowestShotFromTheFarthestStartReachesTheGoal) {
  // The ball's drag is calibrated for this (scenario_config.cc): 0.6 m/s from 1500 mm out
  // and the far corner of the shot area still crosses the goal line.
  PlatformSettings platform;
  SoccerWorld world(platform);
  const double x0 = -field::kHalfLength + 1500, y0 = field::kHalfWidth - 100;
  const double aim = field::kGoalHalfMouth - ball::kRadius;
  const double dx = -field::kHalfLength - x0, dy = -aim - y0, length = std::hypot(dx, dy);
  world.AddBall(x0, y0, false, 0);
  PlaceBall(world.ball(0), x0, y0, 600 * dx / length, 600 * dy / length);
  bool in_goal = false;
  for (int i = 0; i < 6 * 60 && !in_goal; ++i) {
    world.Step();
    in_goal = ToMm(world.ball(0).GetPosition().x) < -field::kHalfLength - ball::kRadius;
  }
  EXPECT_TRUE(in_goal);
}

TEST(SimTest, StepsAreDeterministic) {
  auto run = [] {
    SoccerWorld world(PlatformSettings{});
    world.AddRobot(Pose{-500, 100, 30});
    world.AddBall(-700, 0, false, 0);
    PlaceBall(world.ball(0), 300, 200, -1200, -150);
    world.SetWheels(0, 0.9, 0.4);
    for (int i = 0; i < 300; ++i) world.Step();
    const b2Vec2 r = world.robot(0).GetPosition(), b = world.ball(0).GetPosition();
    return std::vector<float>{r.x, r.y, world.robot(0).GetAngle(), b.x, b.y};
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace cgnp::sim
