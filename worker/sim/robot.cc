#include "sim/robot.h"

#include <algorithm>
#include <cmath>

#include "sim/geometry.h"

namespace cgnp::sim {
namespace {

Outline Rect(double x0, double y0, double x1, double y1) {
  return Outline{{b2Vec2(x0, y0), b2Vec2(x1, y0), b2Vec2(x1, y1), b2Vec2(x0, y1)}};
}

// The eleven-piece decomposition's scoop on the side of the robot given by `sign` (+1 front,
// -1 back): two prongs and three triangles around the pocket.
void AddElevenPieceScoop(double sign, std::vector<Outline>& shapes) {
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

std::vector<Outline> ElevenPieces() {
  std::vector<Outline> shapes = {
      Rect(-robot::kBodyHalfLength, -robot::kHalfSize, robot::kBodyHalfLength, robot::kHalfSize)};
  AddElevenPieceScoop(+1, shapes);
  AddElevenPieceScoop(-1, shapes);
  return shapes;
}

// The outline cut along the x axis, from one pocket's apex to the other's: two convex
// hexagons, the fewest convex pieces of an outline with two reflex corners. RobotOutline's
// first six corners are the left half (y >= 0), its last five and first the right half.
std::vector<Outline> TwoPieces() {
  const std::vector<b2Vec2> outline = RobotOutline();
  Outline left{{outline.begin(), outline.begin() + 6}};
  Outline right{{outline.begin() + 5, outline.end()}};
  right.points_mm.push_back(outline[0]);
  return {left, right};
}

// Mass data of the pieces as drawn (not as Box2D stores them, each edge moved in by the
// polygon radius), at density 1 in Box2D units; the inertia about the robot's origin.
b2MassData OutlineMass(const std::vector<Outline>& shapes) {
  b2MassData total{0, b2Vec2(0, 0), 0};
  for (const Outline& shape : shapes) {
    std::vector<b2Vec2> points;
    for (const b2Vec2& p : shape.points_mm) points.push_back(ToUnits(p.x, p.y));
    b2PolygonShape polygon;
    polygon.Set(points.data(), static_cast<int32>(points.size()));
    b2MassData piece;
    polygon.ComputeMass(&piece, 1.0f);
    total.center += piece.mass * piece.center;
    total.mass += piece.mass;
    total.I += piece.I;
  }
  total.center *= 1.0f / total.mass;
  return total;
}

// The pieces of `body` as Box2D polygons, built once (they never change).
const std::vector<b2PolygonShape>& RobotPolygons(PlatformSettings::RobotBody body) {
  using Body = PlatformSettings::RobotBody;
  static const std::vector<b2PolygonShape> two = ToBox2dPolygons(RobotShapes(Body::kTwoPieces));
  static const std::vector<b2PolygonShape> eleven = ToBox2dPolygons(RobotShapes(Body::kElevenPieces));
  return body == Body::kTwoPieces ? two : eleven;
}

float HeadingRadians(double degrees) { return static_cast<float>(degrees * M_PI / 180.0); }

}  // namespace

std::vector<b2Vec2> RobotOutline() {
  using namespace robot;
  const double tip = kHalfSize, inner = kHalfSize - kProngWidth, apex = kPocketApex;
  return {b2Vec2(apex, 0),     b2Vec2(tip, inner),   b2Vec2(tip, tip),   b2Vec2(-tip, tip),
          b2Vec2(-tip, inner), b2Vec2(-apex, 0),     b2Vec2(-tip, -inner), b2Vec2(-tip, -tip),
          b2Vec2(tip, -tip),   b2Vec2(tip, -inner)};
}

std::vector<Outline> RobotShapes(PlatformSettings::RobotBody body) {
  return body == PlatformSettings::RobotBody::kTwoPieces ? TwoPieces() : ElevenPieces();
}

b2MassData RobotMassData(const PlatformSettings& platform) {
  static const b2MassData outline = OutlineMass(RobotShapes(PlatformSettings::RobotBody::kTwoPieces));
  b2MassData mass = outline;
  const float scale = static_cast<float>(platform.robot_mass_kg) / mass.mass;
  mass.mass *= scale;
  mass.I *= scale;
  return mass;
}

b2Body* CreateRobot(b2World& world, const Pose& pose, const PlatformSettings& platform,
                    uintptr_t user_data) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = ToUnits(pose.x_mm, pose.y_mm);
  def.angle = HeadingRadians(pose.heading_deg);
  b2Body* body = world.CreateBody(&def);
  for (const b2PolygonShape& polygon : RobotPolygons(platform.robot_body)) {
    b2FixtureDef fixture;
    fixture.shape = &polygon;
    fixture.density = 1.0f;
    fixture.friction = 0.3f;
    fixture.userData.pointer = user_data;
    body->CreateFixture(&fixture);
  }
  if (platform.robot_body == PlatformSettings::RobotBody::kElevenPieces) {
    // As before the two-piece body: density 1 over the pieces as Box2D stores them (each
    // 1 mm smaller all round, which drops the thin prongs' share), scaled to the platform's
    // mass: 10% less inertia than the outline's. Every other body has the outline's.
    b2MassData mass;
    body->GetMassData(&mass);
    const float scale = static_cast<float>(platform.robot_mass_kg) / mass.mass;
    mass.mass *= scale;
    mass.I *= scale;
    body->SetMassData(&mass);
  } else {
    const b2MassData mass = RobotMassData(platform);
    body->SetMassData(&mass);
  }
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
