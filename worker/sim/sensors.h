#ifndef CGNP_WORKER_SIM_SENSORS_H_
#define CGNP_WORKER_SIM_SENSORS_H_

#include "cgnp/environment.h"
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
// The nearest point of the keeper line to `p`.
Point NearestKeeperLinePoint(const Point& p);
// Where the ball's path crosses the keeper line: the crossing, clamped to the line, while
// the ball heads for it; otherwise the line's point level with the ball.
Point Interception(const Point& ball, const Point& ball_velocity);
}  // namespace sensing

// The environment of one robot in a SoccerWorld: fills the registry's variables from the
// robot's pose and its lane's ball, and passes wheel commands to the world. TARGET_BALL is
// the ball, TARGET_KEEPER_LINE the nearest point of the keeper line, TARGET_NORTH the point
// of the north wall straight north of the robot.
class RobotEnvironment : public Environment {
 public:
  RobotEnvironment(SoccerWorld& world, int robot, int ball);

  double Read(VariableId id, pb::Target target) const override;
  void SetWheels(double left, double right) override { world_.SetWheels(robot_, left, right); }

 private:
  Point TargetPoint(pb::Target target, const Pose& pose) const;
  Point BallPosition() const;
  Point BallVelocity() const;

  SoccerWorld& world_;
  int robot_;
  int ball_;
};

}  // namespace cgnp::sim

#endif  // CGNP_WORKER_SIM_SENSORS_H_
