#include "sim/sensors.h"

#include <algorithm>
#include <cmath>
#include <optional>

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

double KeeperLineX(const PlatformSettings& platform) { return -field::kHalfLength + platform.keeper_line_mm; }

Point NearestKeeperLinePoint(const Point& p, double line_x, double half_length) {
  return Point{line_x, std::clamp(p.y, -half_length, half_length)};
}

// At least 1 mm/s towards the line and not yet past it.
bool HeadsForLine(const Point& ball, const Point& velocity, double line_x) {
  return velocity.x < -1.0 && ball.x > line_x;
}

double TimeToLine(const Point& ball, const Point& velocity, double line_x) {
  if (!HeadsForLine(ball, velocity, line_x)) return kNeverReachesLine;
  return std::min(kNeverReachesLine, (line_x - ball.x) / velocity.x);
}

Point Interception(const Point& ball, const Point& velocity, double line_x, double half_length, double lead) {
  double y = ball.y;
  if (HeadsForLine(ball, velocity, line_x)) y = ball.y + velocity.y * (line_x + lead - ball.x) / velocity.x;
  return Point{line_x, std::clamp(y, -half_length, half_length)};
}

}  // namespace sensing

namespace {

double Distance(const Pose& pose, const Point& p) {
  return std::hypot(p.x - pose.x_mm, p.y - pose.y_mm);
}

}  // namespace

RobotEnvironment::RobotEnvironment(SoccerWorld& world, int robot, int ball)
    : world_(world),
      robot_(robot),
      ball_(ball),
      line_x_(sensing::KeeperLineX(world.platform())),
      line_half_length_(world.platform().keeper_line_half_length_mm),
      intercept_lead_(world.platform().intercept_lead_mm),
      crossing_reach_(world.platform().intercept_reach_mm > 0 ? world.platform().intercept_reach_mm : line_half_length_) {}

Point RobotEnvironment::BallPosition() const {
  const b2Vec2 p = world_.ball(ball_).GetPosition();
  return Point{ToMm(p.x), ToMm(p.y)};
}

Point RobotEnvironment::BallVelocity() const {
  const b2Vec2 v = world_.ball(ball_).GetLinearVelocity();
  return Point{ToMm(v.x), ToMm(v.y)};
}

// The interception point of the platform's definition; none (INTERCEPTION_UNDEFINED) while
// the ball does not head for the line.
std::optional<Point> RobotEnvironment::InterceptionPoint(const Point& robot) const {
  const Point ball = BallPosition(), velocity = BallVelocity();
  if (sensing::HeadsForLine(ball, velocity, line_x_))
    return sensing::Interception(ball, velocity, line_x_, crossing_reach_, intercept_lead_);
  switch (world_.platform().interception) {
    case PlatformSettings::Interception::kRobotPoint: return sensing::NearestKeeperLinePoint(robot, line_x_, line_half_length_);
    case PlatformSettings::Interception::kUndefined: return std::nullopt;
    case PlatformSettings::Interception::kLineCentre: return Point{line_x_, 0};
    default: return sensing::NearestKeeperLinePoint(ball, line_x_, line_half_length_);   // level with the ball
  }
}

Point RobotEnvironment::TargetPoint(pb::Target target, const Pose& pose) const {
  switch (target) {
    case pb::TARGET_KEEPER_LINE: return sensing::NearestKeeperLinePoint(Point{pose.x_mm, pose.y_mm}, line_x_, line_half_length_);
    case pb::TARGET_NORTH: return Point{pose.x_mm, field::kHalfWidth};
    case pb::TARGET_LINE_CENTRE: return Point{line_x_, 0};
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
    case var::kRobotLeftGoalDistance: return Distance(pose, sensing::NearestKeeperLinePoint(position, line_x_, line_half_length_));
    case var::kLeftGoalInterceptDistance: {
      const auto point = InterceptionPoint(position);
      return point ? Distance(pose, *point) : std::nan("");
    }
    case var::kRobotLeftGoalInterceptAbsAngle: {
      const auto point = InterceptionPoint(position);
      if (!point) return std::nan("");
      if (!world_.platform().intercept_angle_unwrapped) return std::fabs(sensing::AngleTo(pose, *point));
      if (point->x == pose.x_mm && point->y == pose.y_mm) return 0;
      return std::fabs(std::atan2(point->y - pose.y_mm, point->x - pose.x_mm) * 180.0 / M_PI - pose.heading_deg);
    }
    case var::kRobotLineCentreDistance: return Distance(pose, Point{line_x_, 0});
    case var::kBallLineTime: return sensing::TimeToLine(BallPosition(), BallVelocity(), line_x_);
  }
  return 0;
}

}  // namespace cgnp::sim
