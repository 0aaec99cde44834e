// StatusThrottle (worker/service/status_throttle.h): when a worker publishes its status.
// Time passed in, no sleeps.
#include "service/status_throttle.h"

#include <gtest/gtest.h>

namespace cgnp {
namespace {

using Clock = StatusThrottle::Clock;
using namespace std::chrono_literals;

const Clock::time_point kT0 = Clock::time_point{} + 1000s;

TEST(StatusThrottleTest, TheFirstStatusIsDueAtOnce) {
  StatusThrottle throttle(64);
  EXPECT_TRUE(throttle.Due(0, kT0));
  EXPECT_FALSE(throttle.written());
}

TEST(StatusThrottleTest, ASmallChangeWaitsForTheHeartbeat) {
  StatusThrottle throttle(64);   // a quarter: 16
  throttle.Written(10, kT0);
  EXPECT_FALSE(throttle.Due(20, kT0 + 1s)) << "10 -> 20 is less than a quarter of the capacity";
  EXPECT_FALSE(throttle.Due(10, kT0 + 1999ms));
  EXPECT_TRUE(throttle.Due(10, kT0 + 2s));
  EXPECT_EQ(throttle.NextDue(20), kT0 + 2s);
}

TEST(StatusThrottleTest, ASignificantChangeGoesOutAfter100Ms) {
  StatusThrottle throttle(64);
  throttle.Written(10, kT0);
  EXPECT_FALSE(throttle.Due(26, kT0 + 99ms));
  EXPECT_TRUE(throttle.Due(26, kT0 + 100ms)) << "a change by a quarter of the capacity";
  EXPECT_TRUE(throttle.Due(0, kT0 + 100ms)) << "crossing zero";
  EXPECT_EQ(throttle.NextDue(0), kT0 + 100ms);
  throttle.Written(0, kT0 + 100ms);
  EXPECT_TRUE(throttle.Due(1, kT0 + 200ms)) << "crossing zero the other way";
  EXPECT_FALSE(throttle.Due(0, kT0 + 200ms));
}

TEST(StatusThrottleTest, ATinyCapacityCountsEveryTask) {
  StatusThrottle throttle(2);   // a quarter rounds to 0: at least 1
  throttle.Written(1, kT0);
  EXPECT_TRUE(throttle.Due(2, kT0 + 100ms));
}

TEST(StatusThrottleTest, SamplesDroppedGoOutAfter100Ms) {
  StatusThrottle throttle(64);
  throttle.Written(10, kT0, 3);
  EXPECT_FALSE(throttle.Due(10, kT0 + 100ms, 3)) << "nothing new dropped";
  EXPECT_FALSE(throttle.Due(10, kT0 + 99ms, 4));
  EXPECT_TRUE(throttle.Due(10, kT0 + 100ms, 4));
  EXPECT_EQ(throttle.NextDue(10, 4), kT0 + 100ms);
}

}  // namespace
}  // namespace cgnp
