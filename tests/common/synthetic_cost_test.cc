#include "task/synthetic_cost.h"

#include <cmath>

#include <gtest/gtest.h>

namespace cgnp {
namespace {

TEST(SyntheticCostTest, OffCostsNothingAndNoSpreadCostsTheMean) {
  EXPECT_EQ(SyntheticCostSeconds(7, SyntheticCost{}), 0.0);
  for (std::uint64_t id : {1u, 2u, 99u}) EXPECT_DOUBLE_EQ(SyntheticCostSeconds(id, SyntheticCost{20, 0}), 0.020);
}

TEST(SyntheticCostTest, ATaskCostsTheSameWhoeverDrawsItAndTheMeanHolds) {
  const SyntheticCost cost{20, 0.5};
  EXPECT_EQ(SyntheticCostSeconds(12345, cost), SyntheticCostSeconds(12345, cost));
  EXPECT_NE(SyntheticCostSeconds(12345, cost), SyntheticCostSeconds(12346, cost));
  double sum = 0, largest = 0;
  constexpr int kTasks = 200000;
  for (int id = 1; id <= kTasks; ++id) {
    const double c = SyntheticCostSeconds(id, cost);
    ASSERT_GT(c, 0);
    sum += c;
    largest = std::max(largest, c);
  }
  // Log-normal, sigma 0.5: mean 20 ms (standard error of the mean about 0.024 ms here), and a
  // tail to the right: the largest of 200,000 near exp(0.5 x 4.5 - 0.125) = 8 x the mean.
  EXPECT_NEAR(sum / kTasks, 0.020, 0.0002);
  EXPECT_GT(largest, 5 * 0.020);
}

}  // namespace
}  // namespace cgnp
