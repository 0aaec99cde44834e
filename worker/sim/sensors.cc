#include "sim/sensors.h"

#include <algorithm>
#include <cmath>

#include "sim/geometry.h"

namespace cgnp::sim {
namespace sensing {

double NormalizeDegrees(double degrees) {
  double d = std::fmod(degrees, 360.0);
  if (d <= -180.0) d += 360.0;
  if (d > 180.0) d -= 360.0;
  return d;
}

double AngleTo(const Pose& robot, const Point& to) {
  const double dx = to.x - robot.x_mm, dy = to.y - robot.y_mm;
  if (dx == 0 && dy == 0) return 0;
  const double counter_clockwise = std::atan2(dy, dx) * 180.0 / M_PI - robot.heading_deg;
  return NormalizeDegrees(-counter_clockwise);
}

Point NearestKeeperLinePoint(const Point& p) {
  return Point{field::kKeeperLineX,
               std::clamp(p.y, -field::kKeeperLineHalfLength, field::kKeeperLineHalfLength)};
}

Point Interception(const Point& ball, const Point& velocity) {
  double y = ball.y;
  // Heading for the line (at least 1 mm/s towards it) and not yet past it.
  if (velocity.x < -1.0 && ball.x > field::kKeeperLineX)
    y = ball.y + velocity.y * (field::kKeeperLineX - ball.x) / velocity.x;
  return NearestKeeperLinePoint(Point{field::kKeeperLineX, y});
}

}  // namespace sensing

namespace {

double Distance(const Pose& pose, const Point& p) {
  return std::hypot(p.x - pose.x_mm, p.y - pose.y_mm);
}

}  // namespace

RobotEnvironment::RobotEnvironment(SoccerWorld& world, int robot, int ball)
    : world_(world), robot_(robot), ball_(ball) {}

Point RobotEnvironment::BallPosition() const {
  const b2Vec2 p = world_.ball(ball_).GetPosition();
  return Point{ToMm(p.x), ToMm(p.y)};
}

Point RobotEnvironment::BallVelocity() const {
  const b2Vec2 v = world_.ball(ball_).GetLinearVelocity();
  return Point{ToMm(v.x), ToMm(v.y)};
}

Point RobotEnvironment::TargetPoint(pb::Target target, const Pose& pose) const {
  switch (target) {
    case pb::TARGET_KEEPER_LINE: return sensing::NearestKeeperLinePoint(Point{pose.x_mm, pose.y_mm});
    case pb::TARGET_NORTH: return Point{pose.x_mm, field::kHalfWidth};
    default: return BallPosition();
  }
}

double RobotEnvironment::Read(VariableId id, pb::Target target) const {
  const Pose pose = PoseOf(world_.robot(robot_));
  const Point position{pose.x_mm, pose.y_mm};
  switch (id) {
    case var::kTargetAngle: return sensing::AngleTo(pose, TargetPoint(target, pose));
    case var::kAbsTargetAngle: return std::fabs(sensing::AngleTo(pose, TargetPoint(target, pose)));
    case var::kTargetDistance: return Distance(pose, TargetPoint(target, pose));
    case var::kAbsRobotNorthAngle: return std::fabs(sensing::NormalizeDegrees(90.0 - pose.heading_deg));
    case var::kRobotLeftGoalDistance: return Distance(pose, sensing::NearestKeeperLinePoint(position));
    case var::kLeftGoalInterceptDistance:
      return Distance(pose, sensing::Interception(BallPosition(), BallVelocity()));
    case var::kRobotLeftGoalInterceptAbsAngle:
      return std::fabs(sensing::AngleTo(pose, sensing::Interception(BallPosition(), BallVelocity())));
  }
  return 0;
}

}  // namespace cgnp::sim
