#include "sim/field.h"

#include "sim/geometry.h"

namespace cgnp::sim {
namespace {

Outline Rect(double x0, double y0, double x1, double y1) {
  return Outline{{b2Vec2(x0, y0), b2Vec2(x1, y0), b2Vec2(x1, y1), b2Vec2(x0, y1)}};
}

}  // namespace

std::vector<Outline> WallShapes() {
  using namespace field;
  const double outer_x = kHalfLength + kGoalDepth + kWallThickness;
  const double goal_back = kHalfLength + kGoalDepth;
  const double outer_y = kHalfWidth + kWallThickness;
  std::vector<Outline> shapes = {
      Rect(-outer_x, kHalfWidth, outer_x, outer_y),              // north border
      Rect(-outer_x, -outer_y, outer_x, -kHalfWidth),            // south border
      Rect(-outer_x, -kHalfWidth, -goal_back, kHalfWidth),       // behind the left goal
      Rect(goal_back, -kHalfWidth, outer_x, kHalfWidth),         // behind the right goal
      Rect(-goal_back, kGoalHalfMouth, -kHalfLength, kHalfWidth),    // left goal, north side
      Rect(-goal_back, -kHalfWidth, -kHalfLength, -kGoalHalfMouth),  // left goal, south side
      Rect(kHalfLength, kGoalHalfMouth, goal_back, kHalfWidth),      // right goal, north side
      Rect(kHalfLength, -kHalfWidth, goal_back, -kGoalHalfMouth),    // right goal, south side
  };
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      const b2Vec2 corner(sx * kHalfLength, sy * kHalfWidth);
      shapes.push_back(Outline{{corner, b2Vec2(corner.x - sx * kCornerLeg, corner.y),
                                b2Vec2(corner.x, corner.y - sy * kCornerLeg)}});
    }
  return shapes;
}

b2Body* CreateWalls(b2World& world) {
  b2BodyDef def;
  def.type = b2_staticBody;
  b2Body* walls = world.CreateBody(&def);
  for (const Outline& shape : WallShapes()) {
    std::vector<b2Vec2> points;
    for (const b2Vec2& p : shape.points_mm) points.push_back(ToUnits(p.x, p.y));
    b2PolygonShape polygon;
    polygon.Set(points.data(), static_cast<int32>(points.size()));
    b2FixtureDef fixture;
    fixture.shape = &polygon;
    fixture.friction = 0.1f;
    walls->CreateFixture(&fixture);
  }
  return walls;
}

}  // namespace cgnp::sim
