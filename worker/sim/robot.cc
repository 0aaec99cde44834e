#include "sim/robot.h"

#include <algorithm>
#include <cmath>

#include "sim/geometry.h"

namespace cgnp::sim {
namespace {

Outline Rect(double x0, double y0, double x1, double y1) {
  return Outline{{b2Vec2(x0, y0), b2Vec2(x1, y0), b2Vec2(x1, y1), b2Vec2(x0, y1)}};
}

// One scoop, on the side of the robot given by `sign` (+1 front, -1 back).
void AddScoop(double sign, std::vector<Outline>& shapes) {
  using namespace robot;
  const double face = kBodyHalfLength, tip = kHalfSize, inner = kHalfSize - kProngWidth;
  auto p = [sign](double x, double y) { return b2Vec2(sign * x, y); };
  for (double side : {-1.0, 1.0}) {
    const double y0 = side * inner, y1 = side * kHalfSize;
    shapes.push_back(Outline{{p(face, y0), p(tip, y0), p(tip, y1), p(face, y1)}});
  }
  // The pocket runs from the prongs' inner tips to the apex at x = kPocketApex.
  shapes.push_back(Outline{{p(face, inner), p(tip, inner), p(kPocketApex, 0)}});
  shapes.push_back(Outline{{p(face, inner), p(kPocketApex, 0), p(face, -inner)}});
  shapes.push_back(Outline{{p(face, -inner), p(kPocketApex, 0), p(tip, -inner)}});
}

float HeadingRadians(double degrees) { return static_cast<float>(degrees * M_PI / 180.0); }

}  // namespace

std::vector<Outline> RobotShapes() {
  std::vector<Outline> shapes = {
      Rect(-robot::kBodyHalfLength, -robot::kHalfSize, robot::kBodyHalfLength, robot::kHalfSize)};
  AddScoop(+1, shapes);
  AddScoop(-1, shapes);
  return shapes;
}

b2Body* CreateRobot(b2World& world, const Pose& pose, const PlatformSettings& platform,
                    uintptr_t user_data) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = ToUnits(pose.x_mm, pose.y_mm);
  def.angle = HeadingRadians(pose.heading_deg);
  b2Body* body = world.CreateBody(&def);
  for (const Outline& shape : RobotShapes()) {
    const b2PolygonShape polygon = ToBox2dPolygon(shape);
    b2FixtureDef fixture;
    fixture.shape = &polygon;
    fixture.density = 1.0f;
    fixture.friction = 0.3f;
    fixture.userData.pointer = user_data;
    body->CreateFixture(&fixture);
  }
  // Scale density 1 to the platform's mass, keeping the shape's inertia.
  b2MassData mass;
  body->GetMassData(&mass);
  const float scale = static_cast<float>(platform.robot_mass_kg) / mass.mass;
  mass.mass *= scale;
  mass.I *= scale;
  body->SetMassData(&mass);
  return body;
}

Pose PoseOf(const b2Body& body) {
  const b2Vec2 p = body.GetPosition();
  return Pose{ToMm(p.x), ToMm(p.y), static_cast<double>(body.GetAngle()) * 180.0 / M_PI};
}

void PlaceRobot(b2Body& body, const Pose& pose) {
  body.SetTransform(ToUnits(pose.x_mm, pose.y_mm), HeadingRadians(pose.heading_deg));
  body.SetLinearVelocity(b2Vec2(0, 0));
  body.SetAngularVelocity(0);
}

void DriveRobot(b2Body& body, double left, double right, const PlatformSettings& platform) {
  const double top = platform.top_speed_mm_s / kMmPerUnit;       // units/s
  const double track = platform.wheel_track_mm / kMmPerUnit;
  const double max_dv = platform.acceleration_mm_s2 / kMmPerUnit * kStepSeconds;
  const b2Vec2 forward = body.GetWorldVector(b2Vec2(1, 0));
  const double v = b2Dot(forward, body.GetLinearVelocity());
  const double w = body.GetAngularVelocity();
  // The wheels' present ground speeds, each moved towards its command by at most max_dv.
  double vl = v - w * track / 2, vr = v + w * track / 2;
  vl += std::clamp(left * top - vl, -max_dv, max_dv);
  vr += std::clamp(right * top - vr, -max_dv, max_dv);
  const double dv = (vl + vr) / 2 - v;
  const double dw = (vr - vl) / track - w;
  body.ApplyLinearImpulseToCenter(static_cast<float>(body.GetMass() * dv) * forward, true);
  body.ApplyAngularImpulse(static_cast<float>(body.GetInertia() * dw), true);
}

void ApplyRobotFriction(b2Body& body, const PlatformSettings& platform) {
  const b2Vec2 right_normal = body.GetWorldVector(b2Vec2(0, 1));
  const b2Vec2 lateral = b2Dot(right_normal, body.GetLinearVelocity()) * right_normal;
  body.ApplyLinearImpulseToCenter(-body.GetMass() * lateral, true);
  body.ApplyAngularImpulse(static_cast<float>(platform.angular_damping) * body.GetInertia() *
                               -body.GetAngularVelocity(), true);
  const float keep = static_cast<float>(std::exp(-platform.robot_drag_per_s * kStepSeconds));
  body.SetLinearVelocity(keep * body.GetLinearVelocity());
}

}  // namespace cgnp::sim
