#ifndef CGNP_WORKER_SIM_SENSORS_H_
#define CGNP_WORKER_SIM_SENSORS_H_

#include <optional>

#include "cgnp/environment.h"
#include "sim/geometry.h"
#include "sim/platform.h"
#include "sim/world.h"

namespace cgnp::sim {

struct Point {
  double x = 0, y = 0;   // mm
};

// Geometry the environment variables are made of (all mm and degrees).
namespace sensing {
// Degrees in (-180, 180].
double NormalizeDegrees(double degrees);
// The angle from a robot's forward direction to `to`, positive clockwise (target on the
// robot's right), in (-180, 180].
double AngleTo(const Pose& robot, const Point& to);
// The keeper line's x: `keeper_line_mm` in front of the left goal line.
double KeeperLineX(const PlatformSettings& platform);
// The nearest point to `p` of the keeper line at `line_x`, `half_length` either side of the
// centre line.
Point NearestKeeperLinePoint(const Point& p, double line_x = field::kKeeperLineX,
                             double half_length = field::kKeeperLineHalfLength);
// Whether the ball moves towards the keeper line at `line_x` and has not yet passed it.
bool HeadsForLine(const Point& ball, const Point& ball_velocity, double line_x = field::kKeeperLineX);
// Seconds until the ball reaches the keeper line at its present velocity (drag ignored), at
// most kNeverReachesLine, which is also the value while it does not head for the line.
inline constexpr double kNeverReachesLine = 10.0;
double TimeToLine(const Point& ball, const Point& ball_velocity, double line_x = field::kKeeperLineX);
// Where the ball's path crosses the keeper line: the crossing while the ball heads for it,
// otherwise the line's point level with the ball; either clamped to the line's ends,
// `half_length` either side of the centre line. With a `lead`, the crossing's y is taken
// `lead` mm in front of the line (towards the field), where the ball meets the face of a
// keeper standing on it; the point stays on the line.
Point Interception(const Point& ball, const Point& ball_velocity, double line_x = field::kKeeperLineX,
                   double half_length = field::kKeeperLineHalfLength, double lead = 0);
}  // namespace sensing

// The environment of one robot in a SoccerWorld: fills the registry's variables from the
// robot's pose and its lane's ball, and passes wheel commands to the world. TARGET_BALL is
// the ball, TARGET_KEEPER_LINE the nearest point of the keeper line, TARGET_NORTH the point
// of the north wall straight north of the robot, TARGET_LINE_CENTRE the keeper line's middle.
class RobotEnvironment : public Environment {
 public:
  RobotEnvironment(SoccerWorld& world, int robot, int ball);

  double Read(VariableId id, pb::Target target) const override;
  void SetWheels(double left, double right) override { world_.SetWheels(robot_, left, right); }

 private:
  Point TargetPoint(pb::Target target, const Pose& pose) const;
  std::optional<Point> InterceptionPoint(const Point& robot) const;
  Point BallPosition() const;
  Point BallVelocity() const;

  SoccerWorld& world_;
  int robot_;
  int ball_;
  double line_x_;             // the keeper line
  double line_half_length_;
  double intercept_lead_;     // PlatformSettings::intercept_lead_mm
  double crossing_reach_;     // how far along the line a crossing may lie (intercept_reach_mm)
};

}  // namespace cgnp::sim

#endif  // CGNP_WORKER_SIM_SENSORS_H_
