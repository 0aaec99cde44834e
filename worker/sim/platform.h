#ifndef CGNP_WORKER_SIM_PLATFORM_H_
#define CGNP_WORKER_SIM_PLATFORM_H_

#include "sim/geometry.h"

namespace cgnp::sim {

// The physical settings of the simulated platform (common/proto/scenario.proto says what
// each means). Its initial values are the platform's defaults, their one home: a scenario's
// unset fields take them (worker/scenarios/scenario_config.cc, which checks the ranges).
//
// The figures are those of a typical MiroSot robot: 0.5 kg, wheels 60 mm apart. The top
// speed, 1 m/s, is calibrated (the thesis states none): at 1.5 m/s Appendix B's spin nodes
// overshoot and its robots oscillate 15 deg about the ball. Wheel speeds are set, not
// accelerated to (the thesis's nodes "set the wheel speeds" and it names no acceleration):
// 100 m/s^2 reaches any command within one 1/60 s step. Calibrated against the thesis's own
// networks (docs/CALIBRATION.md): at the former 6 m/s^2 its keeper (Appendix D) saved 46% and
// its Goal Defending (C) 90%. Drag: the thesis's strength 2.0 as the robots' velocity decay
// per second; the ball's 0.25 per second, so that the slowest shot (0.6 m/s) from the
// farthest start still crosses the goal line (a test holds this).
struct PlatformSettings {
  double top_speed_mm_s = 1000;
  double acceleration_mm_s2 = 100000;
  double robot_mass_kg = 0.5;
  double wheel_track_mm = 60;
  double robot_drag_per_s = 2.0;
  double ball_drag_per_s = 0.25;
  double angular_damping = 0.1;
  int control_period_steps = 1;
  // From the goal line. 75 mm: through the middle of the goal area (Sections 1, 7.3.1,
  // 7.4.1, 7.4.4 put the keeper in it); 7.4.2 puts it in front of the goal area (187.5 mm
  // for a 75 mm robot).
  double keeper_line_mm = 75;
  // The interception point while the ball does not head for the keeper line.
  enum class Interception { kBallLevel, kRobotPoint, kUndefined, kLineCentre };
  Interception interception = Interception::kBallLevel;
  bool intercept_angle_unwrapped = false;
  // How far in front of the keeper line the interception point's y is taken: 0, the thesis's
  // reading (where the ball's centre crosses the line), or where it meets the face of a keeper
  // on the line (half the robot's width plus the ball's radius, about 59 mm).
  double intercept_lead_mm = 0;
  // How far the keeper line reaches either side of the field's centre line: by default the
  // goal mouth's half width. The interception point is clamped to the line's ends, and
  // RobotLeftGoalDistance and TARGET_KEEPER_LINE measure to the line, so that a keeper sent
  // to the interception point is on the line when it gets there. (Whether a displaced keeper
  // is back in goal is the scenario's own test, against the goal mouth.)
  double keeper_line_half_length_mm = field::kKeeperLineHalfLength;
  // How far either side of the centre line the crossing of a ball heading for the line may be
  // taken; 0, the line's own half length. Longer, a keeper meets an angled shot that crosses
  // the line beyond its end on the way into the mouth, while the line (RobotLeftGoalDistance,
  // TARGET_KEEPER_LINE, the point level with a ball that does not head for it) stays.
  double intercept_reach_mm = 0;
  // The robot's convex pieces in Box2D (sim/robot.h): the same outline either way. Eleven
  // pieces were the platform's until two replaced them; they are kept to reproduce the
  // figures measured with them and to measure against (cgnp-sim-bench), with their own
  // mass as Box2D gave it or, to compare the cut alone, the outline's.
  enum class RobotBody { kTwoPieces, kElevenPieces, kElevenPiecesOutlineMass };
  RobotBody robot_body = RobotBody::kTwoPieces;
  // Whether Box2D finds the ball's contacts with the robot continuously (the ball a bullet)
  // or only at the ends of steps. Discrete was the platform's until the change; a shot
  // reaching the robot's corner mid-step then sank into it, and where it came out depended on
  // how the robot was cut into pieces (docs/BENCHMARKS.md, "Simulation cost").
  enum class BallContact { kContinuous, kDiscrete };
  BallContact ball_contact = BallContact::kContinuous;

  bool operator==(const PlatformSettings&) const = default;
};

}  // namespace cgnp::sim

#endif  // CGNP_WORKER_SIM_PLATFORM_H_
