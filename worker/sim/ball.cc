#include "sim/ball.h"

#include <cmath>

#include "sim/geometry.h"

namespace cgnp::sim {

b2Body* CreateBall(b2World& world, double x_mm, double y_mm, bool sensor, PlatformSettings::BallContact contact,
                   uintptr_t user_data) {
  b2BodyDef def;
  def.type = sensor ? b2_staticBody : b2_dynamicBody;
  def.position = ToUnits(x_mm, y_mm);
  def.bullet = !sensor && contact == PlatformSettings::BallContact::kContinuous;
  b2Body* body = world.CreateBody(&def);
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(ball::kRadius / kMmPerUnit);
  b2FixtureDef fixture;
  fixture.shape = &circle;
  const double area = M_PI * circle.m_radius * circle.m_radius;
  fixture.density = static_cast<float>(ball::kMassKg / area);
  fixture.restitution = static_cast<float>(ball::kRestitution);
  fixture.restitutionThreshold = 0.05f;   // 5 mm/s: slow bounces keep their restitution
  fixture.friction = 0.1f;
  fixture.isSensor = sensor;
  fixture.userData.pointer = user_data;
  body->CreateFixture(&fixture);
  return body;
}

void PlaceBall(b2Body& ball, double x_mm, double y_mm, double vx_mm_s, double vy_mm_s) {
  ball.SetTransform(ToUnits(x_mm, y_mm), 0);
  ball.SetLinearVelocity(ToUnits(vx_mm_s, vy_mm_s));
  ball.SetAngularVelocity(0);
}

void ApplyBallFriction(b2Body& ball, const PlatformSettings& platform) {
  ball.ApplyAngularImpulse(static_cast<float>(platform.angular_damping) * ball.GetInertia() *
                               -ball.GetAngularVelocity(), true);
  const float keep = static_cast<float>(std::exp(-platform.ball_drag_per_s * kStepSeconds));
  ball.SetLinearVelocity(keep * ball.GetLinearVelocity());
}

}  // namespace cgnp::sim
