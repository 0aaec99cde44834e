#ifndef CGNP_WORKER_SCENARIOS_SHOTS_H_
#define CGNP_WORKER_SCENARIOS_SHOTS_H_

#include <cstdint>
#include <vector>

#include "proto/scenario.pb.h"

namespace cgnp {

// A shot at the left goal: where the ball starts and its velocity (mm, mm/s).
struct Shot {
  double x, y, vx, vy;
};

// The stream of a scenario's seed that shots are drawn from (Random::Derive), the same for
// Goal Defending and the keeper, so that for one seed both face the same shots.
inline constexpr std::uint64_t kShotStream = 1;

// `count` shots drawn from `seed`: starts uniformly between the distribution's distances
// from the left wall and at least its margin from the side walls, aimed uniformly across
// the goal mouth inset by the ball's radius, speeds uniform in its range. The n-th shot
// depends only on the seed and n, so every individual faces the same shots.
std::vector<Shot> DrawShots(const pb::ShotDistribution& distribution, int count, std::uint64_t seed);

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_SHOTS_H_
