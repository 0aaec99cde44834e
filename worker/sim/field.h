#ifndef CGNP_WORKER_SIM_FIELD_H_
#define CGNP_WORKER_SIM_FIELD_H_

#include <vector>

#include <box2d/box2d.h>

namespace cgnp::sim {

// An outline to draw: a closed polygon in millimetres.
struct Outline {
  std::vector<b2Vec2> points_mm;   // float is plenty for drawing and for Box2D
};

// The twelve static shapes of the wall (thesis Figure 5.3): four border rectangles (north,
// south, and behind each goal), four rectangles forming the goals' sides and the end walls
// above and below them, and four corner triangles. In millimetres.
std::vector<Outline> WallShapes();

// Adds the wall to `world` as one static body.
b2Body* CreateWalls(b2World& world);

}  // namespace cgnp::sim

#endif  // CGNP_WORKER_SIM_FIELD_H_
