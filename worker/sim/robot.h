#ifndef CGNP_WORKER_SIM_ROBOT_H_
#define CGNP_WORKER_SIM_ROBOT_H_

#include <vector>

#include <box2d/box2d.h>

#include "sim/field.h"
#include "sim/platform.h"

namespace cgnp::sim {

// A robot's pose in millimetres and degrees (heading counter-clockwise from +x, so north is
// 90).
struct Pose {
  double x_mm = 0, y_mm = 0, heading_deg = 0;
};

// The robot's outline in its own frame (mm, x forward), counter-clockwise: a 75 x 75 square
// with a V-shaped pocket in the front and the back between two 10 mm prongs, reaching in to
// x = +-30 (thesis Section 5.1, Figure 5.4: a 55 x 75 main body and a scoop on either end).
std::vector<b2Vec2> RobotOutline();

// The outline's convex pieces, as the platform's `robot_body` says: two hexagons (the
// default), or the eleven pieces of the platform before them (the main body, and per scoop two
// prongs and three pocket triangles), which cost Box2D more for the same outline. Either
// eleven-piece body has the same pieces; only their mass differs (CreateRobot).
std::vector<Outline> RobotShapes(PlatformSettings::RobotBody body);

// The two-piece robot's mass data: the platform's mass spread evenly over the outline, its
// centre, and its inertia about the robot's origin (in Box2D units).
b2MassData RobotMassData(const PlatformSettings& platform);

// Adds a robot to `world` at `pose`, with the platform's mass. `user_data` goes on every
// fixture (the world's collision filter reads it).
b2Body* CreateRobot(b2World& world, const Pose& pose, const PlatformSettings& platform,
                    uintptr_t user_data);

Pose PoseOf(const b2Body& body);
void PlaceRobot(b2Body& body, const Pose& pose);   // and stop it

// Drives the robot towards the commanded wheel speeds (fractions of the top speed, in
// [-1, 1]) as a differential drive whose wheels accelerate at most at the platform's rate.
void DriveRobot(b2Body& body, double left, double right, const PlatformSettings& platform);

// The thesis's per-step friction (Section 5.2): remove lateral velocity (Code 5.1), damp the
// angular velocity (Code 5.2) and decay the velocity (Code 5.3, as a rate per second).
void ApplyRobotFriction(b2Body& body, const PlatformSettings& platform);

}  // namespace cgnp::sim

#endif  // CGNP_WORKER_SIM_ROBOT_H_
