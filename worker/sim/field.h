#ifndef CGNP_WORKER_SIM_FIELD_H_
#define CGNP_WORKER_SIM_FIELD_H_

#include <vector>

#include <box2d/box2d.h>

namespace cgnp::sim {

// An outline to draw: a closed polygon in millimetres.
struct Outline {
  std::vector<b2Vec2> points_mm;   // float is plenty for drawing and for Box2D
};

// The Box2D polygon whose collision outline is `outline`: converted to Box2D units and
// inset by Box2D's polygon skin (b2_polygonRadius, 1 mm here), which Box2D adds back around
// every polygon, so that contact happens at the drawn outline. `outline` must be convex.
b2PolygonShape ToBox2dPolygon(const Outline& outline);
// ToBox2dPolygon of each outline, in order.
std::vector<b2PolygonShape> ToBox2dPolygons(const std::vector<Outline>& outlines);

// The twelve static shapes of the wall (thesis Figure 5.3): four border rectangles (north,
// south, and behind each goal), four rectangles forming the goals' sides and the end walls
// above and below them, and four corner triangles. In millimetres.
std::vector<Outline> WallShapes();

// Adds the wall to `world` as one static body.
b2Body* CreateWalls(b2World& world);

}  // namespace cgnp::sim

#endif  // CGNP_WORKER_SIM_FIELD_H_
