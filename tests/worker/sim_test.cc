// The simulated platform's physics: speeds, outlines, friction, calibration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "scenarios/shots.h"
#include "sim/ball.h"
#include "sim/field.h"
#include "sim/geometry.h"
#include "sim/robot.h"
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

using Body = PlatformSettings::RobotBody;

bool InConvexPiece(const Outline& piece, b2Vec2 p) {
  // Either winding: p is inside when it is on the same side of every edge.
  int left = 0, right = 0;
  const auto& v = piece.points_mm;
  for (size_t i = 0; i < v.size(); ++i) {
    const double c = b2Cross(v[(i + 1) % v.size()] - v[i], p - v[i]);
    left += c > 0;
    right += c < 0;
  }
  return left == 0 || right == 0;
}

bool InOutline(const std::vector<b2Vec2>& outline, b2Vec2 p) {   // even-odd ray casting
  bool inside = false;
  for (size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
    const b2Vec2 a = outline[i], b = outline[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

TEST(SimTest, RobotBodiesHaveTheirPieces) {
  const auto two = RobotShapes(Body::kTwoPieces), eleven = RobotShapes(Body::kElevenPieces);
  ASSERT_EQ(two.size(), 2u);
  ASSERT_EQ(eleven.size(), 11u);
  EXPECT_EQ(RobotShapes(Body::kElevenPiecesOutlineMass).size(), 11u);
  for (const Outline& piece : two) EXPECT_LE(piece.points_mm.size(), static_cast<size_t>(b2_maxPolygonVertices));
}

TEST(SimTest, BothRobotBodiesCoverExactlyTheOutline) {
  // On a grid of points off every edge (the offset 0.0123 mm keeps them off), a point is in
  // some piece of either body exactly when it is inside the outline; no two pieces overlap.
  const std::vector<b2Vec2> outline = RobotOutline();
  int inside = 0;
  for (Body body : {Body::kTwoPieces, Body::kElevenPieces}) {
    const auto pieces = RobotShapes(body);
    for (double x = -40.0123; x < 40; x += 0.25)
      for (double y = -40.0123; y < 40; y += 0.25) {
        const b2Vec2 p(static_cast<float>(x), static_cast<float>(y));
        int covering = 0;
        for (const Outline& piece : pieces) covering += InConvexPiece(piece, p);
        ASSERT_LE(covering, 1) << "pieces overlap at " << x << ", " << y;
        ASSERT_EQ(covering == 1, InOutline(outline, p)) << "at " << x << ", " << y;
        inside += covering;
      }
  }
  EXPECT_GT(inside, 2 * 83000);   // 5,212.5 mm2 at 16 points per mm2: about 83,400 per body
}

TEST(SimTest, TwoPieceRobotHasTheOutlinesMassCentreAndInertia) {
  // The outline's area and polar second moment about its origin by the shoelace sums, apart
  // from Box2D's own polygon mass. The eleven pieces with the outline's mass get the same;
  // with Box2D's mass of their pieces, 10% less inertia.
  const std::vector<b2Vec2> v = RobotOutline();
  double area = 0, moment = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const b2Vec2 a = v[i], b = v[(i + 1) % v.size()];
    const double cross = b2Cross(a, b);
    area += cross / 2;
    moment += cross * (a.x * a.x + a.x * b.x + b.x * b.x + a.y * a.y + a.y * b.y + b.y * b.y) / 12;
  }
  const double mm2_per_unit2 = kMmPerUnit * kMmPerUnit;
  for (Body body : {Body::kTwoPieces, Body::kElevenPiecesOutlineMass, Body::kElevenPieces}) {
    PlatformSettings platform;
    platform.robot_body = body;
    SoccerWorld world(platform);
    world.AddRobot(Pose{0, 0, 0});
    const b2Body& robot = world.robot(0);
    EXPECT_NEAR(robot.GetMass(), platform.robot_mass_kg, 1e-6);
    EXPECT_NEAR(robot.GetLocalCenter().Length(), 0, 1e-6);
    const double expected = platform.robot_mass_kg * moment / area / mm2_per_unit2;
    if (body == Body::kElevenPieces) {
      EXPECT_NEAR(robot.GetInertia() / expected, 814.0 / 904.5, 0.002);
      continue;
    }
    EXPECT_NEAR(robot.GetInertia(), expected, 1e-5 * expected);
    EXPECT_FLOAT_EQ(RobotMassData(platform).I, robot.GetInertia());
  }
}

// The largest sideways speed (mm/s) of a ball shot square at the side of a still robot
// facing north, from 36 mm behind its centre to 36 mm ahead of it, 30 steps after release.
double LargestSidewaysBounce(Body body, PlatformSettings::BallContact contact) {
  double largest = 0;
  for (double offset = -36; offset <= 36; offset += 3) {
    PlatformSettings platform;
    platform.robot_body = body;
    platform.ball_contact = contact;
    SoccerWorld world(platform);
    world.AddRobot(Pose{0, 0, 90});
    world.AddBall(200, offset, /*sensor=*/false, 0);
    PlaceBall(world.ball(0), 200, offset, -1000, 0);
    for (int i = 0; i < 30; ++i) world.Step();
    largest = std::max(largest, std::fabs(ToMm(world.ball(0).GetLinearVelocity().y)));
  }
  return largest;
}

TEST(SimTest, TheRobotsSideBouncesABallAsOneFlatEdge) {
  // Off a flat side the ball turns only by the robot's own turn: under 100 mm/s at the
  // ends, however the ball is met. The eleven pieces' seams, 27.5 mm either side of the
  // centre, kicked a ball sinking into the side near them sideways at up to 330 mm/s
  // (docs/BENCHMARKS.md, "Simulation cost"); met continuously, they kick it less.
  using Contact = PlatformSettings::BallContact;
  EXPECT_LT(LargestSidewaysBounce(Body::kTwoPieces, Contact::kContinuous), 100);
  EXPECT_LT(LargestSidewaysBounce(Body::kTwoPieces, Contact::kDiscrete), 100);
  EXPECT_GT(LargestSidewaysBounce(Body::kElevenPieces, Contact::kDiscrete), 250);
  RecordProperty("eleven_pieces_continuous_mm_s", std::to_string(LargestSidewaysBounce(Body::kElevenPieces, Contact::kContinuous)));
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

// How far (mm) the ball at `local` (robot frame, mm) is into the drawn outline: its radius
// less the distance from its centre to the outline, or plus it with the centre inside.
double SinkIntoOutline(b2Vec2 local) {
  const std::vector<b2Vec2> outline = RobotOutline();
  double nearest = 1e9;
  for (size_t i = 0; i < outline.size(); ++i) {
    const b2Vec2 a = outline[i], ab = outline[(i + 1) % outline.size()] - a;
    const float t = std::clamp(b2Dot(local - a, ab) / ab.LengthSquared(), 0.0f, 1.0f);
    nearest = std::min(nearest, static_cast<double>((local - (a + t * ab)).Length()));
  }
  return ball::kRadius + (InOutline(outline, local) ? nearest : -nearest);
}

// The deepest (mm) the fastest shot (1.6 m/s) sinks into a still robot facing north, over
// shots from 150 mm away in directions 60 degrees either side of east, each aimed at a point
// on the robot's centre line from 40 mm behind its centre to 40 mm ahead (its east corners).
double DeepestSink(PlatformSettings::BallContact contact) {
  double deepest = 0;
  for (int from_deg = -60; from_deg <= 60; from_deg += 10)
    for (double aim = -40; aim <= 40; aim += 4) {
      PlatformSettings platform;
      platform.ball_contact = contact;
      SoccerWorld world(platform);
      world.AddRobot(Pose{0, 0, 90});
      const double angle = from_deg * M_PI / 180, x = 150 * std::cos(angle), y = aim + 150 * std::sin(angle);
      world.AddBall(x, y, /*sensor=*/false, 0);
      PlaceBall(world.ball(0), x, y, -1600 * std::cos(angle), -1600 * std::sin(angle));
      for (int i = 0; i < 20; ++i) {
        world.Step();
        const b2Body& robot = world.robot(0);
        const b2Vec2 local = robot.GetLocalPoint(world.ball(0).GetPosition());
        deepest = std::max(deepest, SinkIntoOutline(kMmPerUnit * local));
      }
    }
  return deepest;
}

TEST(SimTest, AFastShotStopsAtTheRobotsOutline) {
  // Continuous contact: the ball is a Box2D bullet and meets the robot where it reaches it
  // within the step (Box2D's skin and slop: about 1 mm). Met only at the ends of steps, a
  // shot reaching a corner mid-step sinks most of a step's 27 mm into the robot.
  const double continuous = DeepestSink(PlatformSettings::BallContact::kContinuous);
  const double discrete = DeepestSink(PlatformSettings::BallContact::kDiscrete);
  RecordProperty("continuous_mm", std::to_string(continuous));
  RecordProperty("discrete_mm", std::to_string(discrete));
  EXPECT_LT(continuous, 2.0);
  EXPECT_GT(discrete, 10.0);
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
