#ifndef CGNP_WORKER_SIM_GEOMETRY_H_
#define CGNP_WORKER_SIM_GEOMETRY_H_

#include <box2d/box2d.h>

namespace cgnp::sim {

// The FIRA MiroSot Middle League field and robot, in millimetres, with the origin at the
// centre of the field, x towards the right goal and y north. Networks see millimetres and
// degrees; only the Box2D bodies use Box2D units (kMmPerUnit).
//
// Box2D 2.4.1 as Debian builds it has fixed tolerances in its own units: a skin of 0.01
// around every polygon and at most 2 units of motion per step. In decimetres the skin is
// 1 mm and the speed cap 12 m/s; in metres the robot would grow by 10 mm, in millimetres
// nothing could pass 120 mm/s. So 1 Box2D unit is 100 mm.
inline constexpr double kMmPerUnit = 100.0;
inline constexpr double kStepSeconds = 1.0 / 60.0;
inline constexpr int kVelocityIterations = 6;
inline constexpr int kPositionIterations = 2;

inline b2Vec2 ToUnits(double x_mm, double y_mm) {
  return b2Vec2(static_cast<float>(x_mm / kMmPerUnit), static_cast<float>(y_mm / kMmPerUnit));
}
inline double ToMm(float units) { return static_cast<double>(units) * kMmPerUnit; }

namespace field {
inline constexpr double kHalfLength = 1100;     // playing area 2200 x 1800
inline constexpr double kHalfWidth = 900;
inline constexpr double kGoalHalfMouth = 200;   // goals 400 wide, 150 deep
inline constexpr double kGoalDepth = 150;
inline constexpr double kCornerLeg = 70;        // corner triangles
inline constexpr double kGoalAreaDepth = 150;   // markings
inline constexpr double kGoalAreaHalfWidth = 250;
inline constexpr double kPenaltyAreaDepth = 350;
inline constexpr double kPenaltyAreaHalfWidth = 400;
inline constexpr double kWallThickness = 50;
// The keeper line: where a keeper should stand, through the middle of the left goal area
// (75 mm in front of the goal line), across the goal mouth. RobotLeftGoalDistance and the
// interception point are measured to it (Appendix D's 113.72 mm threshold depends on it).
inline constexpr double kKeeperLineX = -kHalfLength + kGoalAreaDepth / 2;
inline constexpr double kKeeperLineHalfLength = kGoalHalfMouth;
}  // namespace field

namespace robot {
inline constexpr double kHalfSize = 37.5;       // 75 x 75 footprint
inline constexpr double kBodyHalfLength = 27.5; // main body 55 (forward) x 75
inline constexpr double kScoopDepth = 10;       // front and back scoops
inline constexpr double kProngWidth = 10;       // the scoops' side rectangles
inline constexpr double kPocketApex = 30;       // the scoops' V pocket reaches in to x = 30
}  // namespace robot

namespace ball {
inline constexpr double kRadius = 21.335;       // a golf ball
inline constexpr double kMassKg = 0.0459;
inline constexpr double kRestitution = 0.9;
}  // namespace ball

}  // namespace cgnp::sim

#endif  // CGNP_WORKER_SIM_GEOMETRY_H_
