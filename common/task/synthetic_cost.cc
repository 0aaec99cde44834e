#include "task/synthetic_cost.h"

#include <cmath>

#include "util/random.h"

namespace cgnp {

double SyntheticCostSeconds(std::uint64_t task_id, const SyntheticCost& cost) {
  if (cost.mean_ms <= 0) return 0;
  Random random(Random::Derive(0x5ca1eb3c4, task_id));
  // Box-Muller: a standard normal from two uniforms (1 - u keeps the logarithm finite).
  const double u1 = 1.0 - random.Uniform01(), u2 = random.Uniform01();
  const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  // exp(sigma z - sigma^2 / 2) has mean 1.
  return cost.mean_ms / 1000.0 * std::exp(cost.sigma * z - cost.sigma * cost.sigma / 2);
}

}  // namespace cgnp
