#ifndef CGNP_TASK_SYNTHETIC_COST_H_
#define CGNP_TASK_SYNTHETIC_COST_H_

#include <cstdint>

namespace cgnp {

// The time a synthetic evaluation takes (issue 15's scale model: `cgnp-worker serve
// --test-noop-evaluation --test-cost-ms M --test-cost-sigma S`, and cgnp-scale-bench, which
// predicts the same costs): log-normal with mean `mean_ms` and log-space spread `sigma`
// (0: every task takes exactly the mean), a long tail to the right as real evaluations
// have (a keeper that saves more shots runs longer). Drawn from the task id alone, so a task
// costs the same on whichever worker takes it.
struct SyntheticCost {
  double mean_ms = 0;   // 0: off
  double sigma = 0;
};

double SyntheticCostSeconds(std::uint64_t task_id, const SyntheticCost& cost);

}  // namespace cgnp

#endif  // CGNP_TASK_SYNTHETIC_COST_H_
