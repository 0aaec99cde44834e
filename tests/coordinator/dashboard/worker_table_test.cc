// WorkerTable: the workers the dashboard lists, by the coordinator's rules (WorkerRegistry),
// with when each was last heard of and its rate. No DDS: writers and their participants are
// given as the reader would look them up.
#include "dashboard/worker_table.h"

#include <set>

#include <gtest/gtest.h>

#include "cgnp.h"
#include "util/build_info.h"

namespace cgnp {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

dds::WorkerStatusMsg Status(const std::string& id, std::uint64_t done, dds_instance_handle_t writer = 1) {
  return {.worker_id = id, .host = "host-" + id, .pid = 7, .threads = 2, .capacity = 64, .in_hand = 5,
          .tasks_done = done, .build_fingerprint = kBuildFingerprint, .protocol_version = cgnp_WIRE_PROTOCOL_VERSION,
          .publication_handle = writer};
}

class WorkerTableTest : public ::testing::Test {
 protected:
  void Observe(const dds::WorkerStatusMsg& s, WorkerTable::Clock::time_point at) {
    table_.Observe(s, [&] { return "participant-" + std::to_string(s.publication_handle); },
                   [&](dds_instance_handle_t h) { return live_writers_.count(h) > 0; }, at);
  }

  WorkerTable table_;
  std::set<dds_instance_handle_t> live_writers_ = {1, 2};
  const WorkerTable::Clock::time_point t0_ = WorkerTable::Clock::now();
};

TEST_F(WorkerTableTest, AWorkerShowsItsStatusItsRateAndWhenItWasLastHeardOf) {
  Observe(Status("a", 100), t0_);
  Observe(Status("a", 150), t0_ + milliseconds(500));   // inside the window: no rate yet
  EXPECT_EQ(table_.Rows(t0_ + seconds(1))[0].tasks_per_s, 0);
  Observe(Status("a", 300), t0_ + seconds(4));
  const std::vector<WorkerRow> rows = table_.Rows(t0_ + seconds(5));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].id, "a");
  EXPECT_EQ(rows[0].host, "host-a");
  EXPECT_EQ(rows[0].threads, 2);
  EXPECT_EQ(rows[0].capacity, 64);
  EXPECT_EQ(rows[0].in_hand, 5);
  EXPECT_EQ(rows[0].tasks_done, 300u);
  EXPECT_DOUBLE_EQ(rows[0].tasks_per_s, 50);   // 200 tasks in 4 s
  EXPECT_DOUBLE_EQ(rows[0].last_seen_s, 1);
  EXPECT_TRUE(rows[0].alive);
  EXPECT_TRUE(rows[0].usable);
}

TEST_F(WorkerTableTest, AWorkerThatDisposesItsStatusOrWhoseWriterIsGoneIsNotAlive) {
  Observe(Status("a", 1, 1), t0_);
  Observe(Status("b", 1, 2), t0_);
  dds::WorkerStatusMsg disposed{.worker_id = "a", .alive = false, .publication_handle = 1};
  Observe(disposed, t0_ + seconds(1));
  live_writers_.erase(2);   // b's lease ran out
  table_.Expire([&](dds_instance_handle_t h) { return live_writers_.count(h) > 0; });
  const std::vector<WorkerRow> rows = table_.Rows(t0_ + seconds(2));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_FALSE(rows[0].alive);
  EXPECT_EQ(rows[0].host, "host-a") << "what it said last stays";
  EXPECT_EQ(rows[0].tasks_per_s, 0);
  EXPECT_FALSE(rows[1].alive);
}

TEST_F(WorkerTableTest, AnImpostorsStatusChangesNothing) {
  Observe(Status("a", 100, 1), t0_);
  dds::WorkerStatusMsg forged = Status("a", 999999, 2);
  forged.host = "forged";
  Observe(forged, t0_ + seconds(3));
  const std::vector<WorkerRow> rows = table_.Rows(t0_ + seconds(3));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].host, "host-a");
  EXPECT_EQ(rows[0].tasks_done, 100u);
  EXPECT_DOUBLE_EQ(rows[0].last_seen_s, 3);
}

TEST_F(WorkerTableTest, AWorkerOfAnotherBuildIsListedAsNotUsable) {
  dds::WorkerStatusMsg other = Status("old", 1);
  other.build_fingerprint = "another build";
  Observe(other, t0_);
  const std::vector<WorkerRow> rows = table_.Rows(t0_);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(rows[0].alive);
  EXPECT_FALSE(rows[0].usable);
}

}  // namespace
}  // namespace cgnp
