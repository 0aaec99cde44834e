// LiveHistory: the curve of a live run from the progress records the dashboard saw.
#include "dashboard/live_history.h"

#include <limits>

#include <gtest/gtest.h>

namespace cgnp {
namespace {

dds::Progress Record(const std::string& run_id, int generation, double best, double mean) {
  dds::Progress p;
  p.run_id = run_id;
  p.name = "smoke";
  p.generation = generation;
  p.best = best;
  p.mean = mean;
  return p;
}

TEST(LiveHistoryTest, EachNewGenerationAddsAPoint) {
  LiveHistory history;
  history.Add(Record("a", 0, 0.5, 0.1));
  history.Add(Record("a", 1, 0.6, 0.2));
  history.Add(Record("b", 0, 0.9, 0.3));
  EXPECT_EQ(history.Points("a"), (std::vector<LivePoint>{{0, 0.5, 0.1}, {1, 0.6, 0.2}}));
  EXPECT_EQ(history.Points("b").size(), 1u);
  EXPECT_TRUE(history.Points("c").empty());
}

TEST(LiveHistoryTest, RepeatedOldOrForgedRecordsDoNotMoveTheCurve) {
  LiveHistory history;
  history.Add(Record("a", 2, 0.5, 0.1));
  history.Add(Record("a", 2, 9, 9));    // the same generation again (a repeated sample)
  history.Add(Record("a", 1, 9, 9));    // backwards
  history.Add(Record("a", 3, std::numeric_limits<double>::quiet_NaN(), 0));
  history.Add(Record("a", 4, std::numeric_limits<double>::infinity(), 0));
  history.Add(Record("a", -5, 1, 1));
  dds::Progress state_change;   // only an instance state: no numbers
  state_change.run_id = "a";
  state_change.generation = 10;
  history.Add(state_change);
  EXPECT_EQ(history.Points("a"), (std::vector<LivePoint>{{2, 0.5, 0.1}}));
}

TEST(LiveHistoryTest, RunsAreBounded) {
  LiveHistory history;
  for (std::size_t i = 0; i < LiveHistory::kMaxRuns + 5; ++i) history.Add(Record("run" + std::to_string(i), 0, 1, 1));
  EXPECT_EQ(history.Points("run0").size(), 1u);
  EXPECT_TRUE(history.Points("run" + std::to_string(LiveHistory::kMaxRuns)).empty());
}

}  // namespace
}  // namespace cgnp
