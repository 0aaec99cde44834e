#include "render/episode_recorder.h"

#include <cmath>

#include "sim/geometry.h"
#include "sim/world.h"

namespace cgnp {

void TrailRecorder::Add(Trail& trail, const TrailPoint& point) const {
  if (trail.pieces.empty() || broken_) {
    trail.pieces.push_back({point});
    return;
  }
  const TrailPoint& last = trail.pieces.back().back();
  if (last.x_mm == point.x_mm && last.y_mm == point.y_mm && last.heading_deg == point.heading_deg) return;
  if (std::hypot(point.x_mm - last.x_mm, point.y_mm - last.y_mm) > kJumpMm) trail.pieces.push_back({point});
  else trail.pieces.back().push_back(point);
}

void TrailRecorder::Frame(const sim::SoccerWorld& world) {
  if (full()) return;
  if (static_cast<int>(robots_.size()) < world.robot_count()) robots_.resize(world.robot_count());
  if (static_cast<int>(balls_.size()) < world.ball_count()) balls_.resize(world.ball_count());
  for (int i = 0; i < world.robot_count(); ++i) Add(robots_[i], sim::PoseOf(world.robot(i)));
  for (int i = 0; i < world.ball_count(); ++i) {
    const b2Vec2 p = world.ball(i).GetPosition();
    Add(balls_[i], TrailPoint{sim::ToMm(p.x), sim::ToMm(p.y), 0});
  }
  broken_ = false;
  ++frames_;
}

void TrailRecorder::Cut() {
  if (full()) return;
  ++cuts_;
  broken_ = true;
}

}  // namespace cgnp
