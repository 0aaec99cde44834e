#ifndef CGNP_WORKER_SIM_BALL_H_
#define CGNP_WORKER_SIM_BALL_H_

#include <box2d/box2d.h>

#include "sim/platform.h"

namespace cgnp::sim {

// Adds a golf ball (radius 21.335 mm, 46 g, restitution 0.9) at (x, y) mm. A sensor ball
// reports touches but does not move or push (the pursuit scenario's per-robot targets).
// With `contact` continuous, a moving ball is a Box2D bullet: its time of impact with the
// robot is found within the step, as every body's with the walls always is.
b2Body* CreateBall(b2World& world, double x_mm, double y_mm, bool sensor, PlatformSettings::BallContact contact,
                   uintptr_t user_data);

// Puts the ball at (x, y) mm moving at (vx, vy) mm/s.
void PlaceBall(b2Body& ball, double x_mm, double y_mm, double vx_mm_s, double vy_mm_s);

// Per-step friction: angular damping (Code 5.2) and velocity decay (Code 5.3).
void ApplyBallFriction(b2Body& ball, const PlatformSettings& platform);

}  // namespace cgnp::sim

#endif  // CGNP_WORKER_SIM_BALL_H_
