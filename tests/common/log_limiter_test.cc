// LogLimiter (common/util/log_limiter.h): a flood of drops gives a few log lines, and the
// next line says how many were held back.
#include "util/log_limiter.h"

#include <gtest/gtest.h>

namespace cgnp {
namespace {

using std::chrono::seconds;

TEST(LogLimiterTest, AFloodGivesABurstPerWindowAndTheNextLineCountsTheRest) {
  LogLimiter limiter(2, seconds(10));
  const LogLimiter::Clock::time_point t0{};
  EXPECT_TRUE(limiter.Allow("drop", t0));
  EXPECT_TRUE(limiter.Allow("drop", t0 + seconds(1)));
  for (int i = 0; i < 1000; ++i) EXPECT_FALSE(limiter.Allow("drop", t0 + seconds(2)));
  EXPECT_TRUE(limiter.Allow("other", t0 + seconds(2))) << "each kind has its own budget";
  EXPECT_TRUE(limiter.Allow("drop", t0 + seconds(10))) << "a new window";
  EXPECT_EQ(limiter.Suppressed("drop"), " (1000 more like it not logged)");
  EXPECT_EQ(limiter.Suppressed("drop"), "");
}

}  // namespace
}  // namespace cgnp
