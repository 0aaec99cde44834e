// ProgressTable: how monitor and dashboard fold cgnp_progress records into runs.
#include "progress_table.h"

#include <gtest/gtest.h>

namespace cgnp {
namespace {

using Change = ProgressTable::Change;

dds::Progress Record(const std::string& run_id, int generation) {
  dds::Progress p;
  p.run_id = run_id;
  p.name = "smoke";
  p.phase = "ga";
  p.generation = generation;
  return p;
}

TEST(ProgressTableTest, ARecordWithoutARunIdIsIgnored) {
  ProgressTable table;
  EXPECT_EQ(table.Merge(Record("", 1)), Change::kNone);
  EXPECT_TRUE(table.runs().empty());
}

TEST(ProgressTableTest, TheLatestRecordOfARunIsKept) {
  ProgressTable table;
  EXPECT_EQ(table.Merge(Record("a", 1)), Change::kNewRun);
  EXPECT_EQ(table.Merge(Record("a", 2)), Change::kUpdated);
  EXPECT_EQ(table.Merge(Record("b", 1)), Change::kNewRun);
  ASSERT_EQ(table.runs().size(), 2u);
  EXPECT_EQ(table.runs().at("a").generation, 2);
}

TEST(ProgressTableTest, AnInstanceStateChangeKeepsWhatIsKnownAndMarksTheRunGone) {
  ProgressTable table;
  table.Merge(Record("a", 3));
  dds::Progress gone;
  gone.run_id = "a";
  gone.alive = false;
  EXPECT_EQ(table.Merge(gone), Change::kUpdated);
  EXPECT_FALSE(table.runs().at("a").alive);
  EXPECT_EQ(table.runs().at("a").generation, 3);
  EXPECT_EQ(table.runs().at("a").name, "smoke");
}

}  // namespace
}  // namespace cgnp
