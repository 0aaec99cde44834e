#include "scenarios/frame_log.h"

#include <cstdio>

#include "sim/geometry.h"
#include "sim/world.h"

namespace cgnp {
namespace {

// "step,kind,index,x_mm,y_mm," in 0.01 mm: finer than anything the platform resolves.
void AppendPosition(std::string& csv, long step, const char* kind, int index, const b2Body& body) {
  const b2Vec2 p = body.GetPosition();
  char text[96];
  std::snprintf(text, sizeof text, "%ld,%s,%d,%.2f,%.2f,", step, kind, index, sim::ToMm(p.x), sim::ToMm(p.y));
  csv += text;
}

// "vx_mm_s,vy_mm_s," in 0.1 mm/s.
void AppendVelocity(std::string& csv, const b2Body& body) {
  const b2Vec2 v = body.GetLinearVelocity();
  char text[64];
  std::snprintf(text, sizeof text, "%.1f,%.1f,", sim::ToMm(v.x), sim::ToMm(v.y));
  csv += text;
}

}  // namespace

void FrameLog::Frame(const sim::SoccerWorld& world) {
  char text[96];
  for (int i = 0; i < world.robot_count(); ++i) {
    const b2Body& robot = world.robot(i);
    const auto [left, right] = world.wheels(i);
    AppendPosition(csv_, frames_, "robot", i, robot);
    std::snprintf(text, sizeof text, "%.2f,", sim::PoseOf(robot).heading_deg);
    csv_ += text;
    AppendVelocity(csv_, robot);
    std::snprintf(text, sizeof text, "%.3f,%.3f\n", left, right);
    csv_ += text;
  }
  for (int i = 0; i < world.ball_count(); ++i) {
    AppendPosition(csv_, frames_, "ball", i, world.ball(i));
    csv_ += ",";   // no heading
    AppendVelocity(csv_, world.ball(i));
    csv_ += ",\n";  // no wheels
  }
  ++frames_;
}

}  // namespace cgnp
