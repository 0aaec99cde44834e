// LiveHistory: the curve of a live run from the cgnp_generation samples the dashboard took,
// told by the participant bound to the run only.
#include "dashboard/live_history.h"

#include <limits>

#include <gtest/gtest.h>

namespace cgnp {
namespace {

constexpr char kOwn[] = "participant-own";
constexpr char kRogue[] = "participant-rogue";

dds::GenerationMsg Sample(const std::string& run_id, int generation, double best, double mean = 0.1,
                          double min = 0.0) {
  return {.run_id = run_id, .generation = generation, .phase = "ga", .best = best, .mean = mean, .min = min};
}

TEST(LiveHistoryTest, EachNewGenerationOfTheBoundParticipantAddsAPoint) {
  LiveHistory history;
  history.Bind("a", kOwn);
  history.Add(kOwn, Sample("a", 0, 0.5, 0.1, 0.0));
  dds::GenerationMsg climb = Sample("a", 1, 0.6, 0.2, 0.1);
  climb.phase = "hill_climbing";
  history.Add(kOwn, climb);
  history.Bind("b", kOwn);
  history.Add(kOwn, Sample("b", 0, 0.9));
  EXPECT_EQ(history.Points("a"), (std::vector<LivePoint>{{0, 0.5, 0.1, 0.0, false}, {1, 0.6, 0.2, 0.1, true}}));
  EXPECT_EQ(history.Points("b").size(), 1u);
  EXPECT_TRUE(history.Points("c").empty());
}

TEST(LiveHistoryTest, SamplesBeforeTheBindAreKeptPerParticipantAndOnlyTheBoundOnesCount) {
  LiveHistory history;
  history.Add(kRogue, Sample("a", 0, 99));
  history.Add(kOwn, Sample("a", 0, 0.5));
  history.Add(kRogue, Sample("a", 1, 99));
  history.Add(kOwn, Sample("a", 1, 0.6));
  EXPECT_TRUE(history.Points("a").empty()) << "no curve before the run's progress names its writer";
  history.Bind("a", kOwn);
  history.Bind("a", kRogue);   // a second bind changes nothing
  history.Add(kRogue, Sample("a", 2, 99));
  history.Add(kOwn, Sample("a", 2, 0.7));
  const std::vector<LivePoint> points = history.Points("a");
  ASSERT_EQ(points.size(), 3u);
  for (const LivePoint& p : points) EXPECT_LT(p.max, 1);
  EXPECT_EQ(history.point_count(), 3u) << "the rogue's points are forgotten";
}

TEST(LiveHistoryTest, RepeatedOldOrNonFiniteSamplesDoNotMoveTheCurve) {
  LiveHistory history;
  history.Bind("a", kOwn);
  history.Add(kOwn, Sample("a", 2, 0.5));
  history.Add(kOwn, Sample("a", 2, 9));   // the same generation again
  history.Add(kOwn, Sample("a", 1, 9));   // backwards
  history.Add(kOwn, Sample("a", 3, std::numeric_limits<double>::quiet_NaN()));
  history.Add(kOwn, Sample("a", 4, std::numeric_limits<double>::infinity()));
  history.Add(kOwn, Sample("a", 5, 1, std::numeric_limits<double>::quiet_NaN()));
  history.Add(kOwn, Sample("a", 6, 1, 0, -std::numeric_limits<double>::infinity()));
  history.Add(kOwn, Sample("a", -5, 1));
  history.Add("", Sample("a", 7, 1));     // a writer no longer matched
  EXPECT_EQ(history.Points("a"), (std::vector<LivePoint>{{2, 0.5, 0.1, 0.0, false}}));
}

TEST(LiveHistoryTest, RunsWritersAndPointsAreBounded) {
  LiveHistory history;
  history.Bind("run0", kOwn);
  history.Add(kOwn, Sample("run0", 0, 1));
  // A flood of runs never bound: the bound one stays, the table never grows past its bound.
  for (std::size_t i = 1; i < 2 * LiveHistory::kMaxRuns; ++i)
    history.Add(kRogue, Sample("run" + std::to_string(i), 0, 1));
  EXPECT_EQ(history.Points("run0").size(), 1u);
  EXPECT_LE(history.point_count(), LiveHistory::kMaxRuns);
  // A new real run still gets its curve: a run never bound makes room.
  history.Bind("new", kOwn);
  history.Add(kOwn, Sample("new", 0, 1));
  EXPECT_EQ(history.Points("new").size(), 1u);
  // Writers per run before the bind.
  for (std::size_t i = 0; i < LiveHistory::kMaxWritersPerRun + 3; ++i)
    history.Add("writer" + std::to_string(i), Sample("crowded", 0, 1));
  history.Bind("crowded", "writer" + std::to_string(LiveHistory::kMaxWritersPerRun + 1));
  EXPECT_TRUE(history.Points("crowded").empty());
}

TEST(LiveHistoryTest, PointsInAllAreBounded) {
  LiveHistory history;
  history.Bind("long", kOwn);
  for (std::size_t g = 0; g < LiveHistory::kMaxPoints + 10; ++g)
    history.Add(kOwn, Sample("long", static_cast<int>(g), 1));
  EXPECT_EQ(history.point_count(), LiveHistory::kMaxPoints);
  EXPECT_EQ(history.Points("long").size(), LiveHistory::kMaxPoints);
}

}  // namespace
}  // namespace cgnp
