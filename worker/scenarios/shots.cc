#include "scenarios/shots.h"

#include <cmath>

#include "sim/geometry.h"
#include "util/random.h"

namespace cgnp {

std::vector<Shot> DrawShots(const pb::ShotDistribution& d, int count, std::uint64_t seed) {
  using namespace sim;
  Random random(seed);
  std::vector<Shot> shots;
  shots.reserve(count);
  const double mouth = field::kGoalHalfMouth - ball::kRadius;
  for (int i = 0; i < count; ++i) {
    const double x = -field::kHalfLength + random.Uniform(d.min_distance_mm(), d.max_distance_mm());
    const double y = random.Uniform(-field::kHalfWidth + d.side_margin_mm(), field::kHalfWidth - d.side_margin_mm());
    const double aim_y = random.Uniform(-mouth, mouth);
    const double speed = random.Uniform(d.min_speed_mm_s(), d.max_speed_mm_s());
    const double dx = -field::kHalfLength - x, dy = aim_y - y;
    const double length = std::hypot(dx, dy);
    shots.push_back(Shot{x, y, speed * dx / length, speed * dy / length});
  }
  return shots;
}

}  // namespace cgnp
