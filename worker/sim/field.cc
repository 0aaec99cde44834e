#include "sim/field.h"

#include <algorithm>

#include "sim/geometry.h"

namespace cgnp::sim {
namespace {

Outline Rect(double x0, double y0, double x1, double y1) {
  return Outline{{b2Vec2(x0, y0), b2Vec2(x1, y0), b2Vec2(x1, y1), b2Vec2(x0, y1)}};
}

// `points` (convex, counter-clockwise) with every edge moved inwards by `distance`.
std::vector<b2Vec2> Inset(const std::vector<b2Vec2>& points, double distance) {
  const size_t n = points.size();
  std::vector<b2Vec2> result;
  for (size_t i = 0; i < n; ++i) {
    // The new vertex i is where the moved edges (i-1, i) and (i, i+1) meet.
    const b2Vec2 prev = points[(i + n - 1) % n], here = points[i], next = points[(i + 1) % n];
    b2Vec2 e1 = here - prev, e2 = next - here;
    e1.Normalize();
    e2.Normalize();
    const b2Vec2 n1(-e1.y, e1.x), n2(-e2.y, e2.x);   // inward normals of a CCW polygon
    const b2Vec2 bisector = n1 + n2;
    const double scale = distance / (1.0 + b2Dot(n1, n2));   // |bisector| projects to 1 + cos
    result.push_back(here + static_cast<float>(scale) * bisector);
  }
  return result;
}

bool CounterClockwise(const std::vector<b2Vec2>& points) {
  double area = 0;
  for (size_t i = 0; i < points.size(); ++i) area += b2Cross(points[i], points[(i + 1) % points.size()]);
  return area > 0;
}

}  // namespace

b2PolygonShape ToBox2dPolygon(const Outline& outline) {
  std::vector<b2Vec2> points;
  for (const b2Vec2& p : outline.points_mm) points.push_back(ToUnits(p.x, p.y));
  if (!CounterClockwise(points)) std::reverse(points.begin(), points.end());
  points = Inset(points, b2_polygonRadius);
  b2PolygonShape polygon;
  polygon.Set(points.data(), static_cast<int32>(points.size()));
  return polygon;
}

std::vector<b2PolygonShape> ToBox2dPolygons(const std::vector<Outline>& outlines) {
  std::vector<b2PolygonShape> polygons;
  for (const Outline& outline : outlines) polygons.push_back(ToBox2dPolygon(outline));
  return polygons;
}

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
  // Built once: every pursuit run and every Goal Defending shot makes a world.
  static const std::vector<b2PolygonShape> polygons = ToBox2dPolygons(WallShapes());
  for (const b2PolygonShape& polygon : polygons) {
    b2FixtureDef fixture;
    fixture.shape = &polygon;
    fixture.friction = 0.1f;
    walls->CreateFixture(&fixture);
  }
  return walls;
}

}  // namespace cgnp::sim
