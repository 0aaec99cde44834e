// WorkerWait (coordinator/worker_wait.h): how long tasks have waited with no worker that may
// take them, when the dispatcher says so and when it gives up. Time passed in: no DDS, no
// sleeps.
#include "worker_wait.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "evaluator.h"

namespace cgnp {
namespace {

using Clock = WorkerWait::Clock;

const Clock::time_point kT0 = Clock::time_point{} + std::chrono::seconds(1000);

// kT0 + `seconds`.
Clock::time_point At(double seconds) {
  return kT0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// Unserved at At(s) for each of `seconds`, what each returned.
std::vector<int> UnservedAt(WorkerWait& wait, const std::vector<double>& seconds) {
  std::vector<int> said;
  for (double s : seconds) said.push_back(wait.Unserved(At(s)));
  return said;
}

TEST(WorkerWaitTest, SaysItWaitsAtOnceThenEveryFiveSeconds) {
  WorkerWait wait(60);
  wait.Start(kT0);
  // Every 5 s after it last said so: 16.7 s late, so next at 21 s.
  EXPECT_EQ(UnservedAt(wait, {0, 0.5, 4.9, 5, 5.1, 9.9, 10.2, 14, 16.7, 20.9, 21, 22}),
            (std::vector<int>{0, -1, -1, 5, -1, -1, 10, -1, 16, -1, 21, -1}));
}

TEST(WorkerWaitTest, GivesUpPastTheTimeoutNamingTheSecondsWaited) {
  WorkerWait wait(30);
  wait.Start(kT0);
  EXPECT_EQ(wait.timeout_s(), 30);
  EXPECT_EQ(wait.Unserved(At(30)), 30);   // at the timeout: still waiting
  try {
    wait.Unserved(At(31));
    FAIL() << "no RunFailure past the timeout";
  } catch (const RunFailure& e) {
    EXPECT_EQ(std::string(e.what()), "no matching worker on the domain for 31 s");
  }
}

TEST(WorkerWaitTest, TheWaitCountsFromStart) {
  WorkerWait wait(10);
  wait.Start(At(100));
  EXPECT_EQ(wait.Unserved(At(108)), 8);   // 8 s since Start, not 108
  EXPECT_THROW(wait.Unserved(At(111)), RunFailure);
}

TEST(WorkerWaitTest, ServedStartsTheWaitAndItsMessagesAfresh) {
  WorkerWait wait(10);
  wait.Start(kT0);
  EXPECT_EQ(UnservedAt(wait, {0, 5, 9}), (std::vector<int>{0, 5, -1}));
  wait.Served(At(9));
  // 9 s after the Start but none after Served: no failure, and it says so at once again.
  EXPECT_EQ(UnservedAt(wait, {12, 13, 14, 15, 19}), (std::vector<int>{3, -1, -1, -1, 10}));
  EXPECT_THROW(wait.Unserved(At(19.5)), RunFailure);
}

TEST(WorkerWaitTest, ServedAgainAndAgainNeverTimesOut) {
  WorkerWait wait(1);
  wait.Start(kT0);
  for (int s = 1; s <= 100; ++s) wait.Served(At(s));
  EXPECT_EQ(wait.Unserved(At(100.5)), 0);
}

}  // namespace
}  // namespace cgnp
