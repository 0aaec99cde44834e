// ProgressTable: how monitor and dashboard fold cgnp_progress records into runs.
#include "progress_table.h"

#include <gtest/gtest.h>

namespace cgnp {
namespace {

using Change = ProgressTable::Change;

dds::Progress Record(const std::string& run_id, int generation, std::uint64_t writer = 7) {
  dds::Progress p;
  p.run_id = run_id;
  p.name = "smoke";
  p.phase = "ga";
  p.generation = generation;
  p.publication_handle = writer;
  return p;
}

std::function<std::string()> Named(const std::string& writer) {
  return [writer] { return writer; };
}

TEST(ProgressTableTest, ARecordWithoutARunIdIsIgnored) {
  ProgressTable table;
  EXPECT_EQ(table.Merge(Record("", 1), Named("w")), Change::kNone);
  EXPECT_TRUE(table.runs().empty());
  EXPECT_TRUE(table.rows().empty());
}

TEST(ProgressTableTest, TheLatestRecordOfARunIsKept) {
  ProgressTable table;
  EXPECT_EQ(table.Merge(Record("a", 1), Named("w")), Change::kNewRun);
  EXPECT_EQ(table.Merge(Record("a", 2), Named("w")), Change::kUpdated);
  EXPECT_EQ(table.Merge(Record("b", 1), Named("w")), Change::kNewRun);
  ASSERT_EQ(table.runs().size(), 2u);
  EXPECT_EQ(table.runs().at("a").generation, 2);
}

TEST(ProgressTableTest, AnInstanceStateChangeKeepsWhatIsKnownAndMarksTheRunGone) {
  ProgressTable table;
  table.Merge(Record("a", 3), Named("w"));
  dds::Progress gone;
  gone.run_id = "a";
  gone.alive = false;
  gone.publication_handle = 7;
  EXPECT_EQ(table.Merge(gone, Named("w")), Change::kUpdated);
  EXPECT_FALSE(table.runs().at("a").alive);
  EXPECT_EQ(table.runs().at("a").generation, 3);
  EXPECT_EQ(table.runs().at("a").name, "smoke");
}

TEST(ProgressTableTest, AnotherWritersRecordUnderARunsIdGetsARowOfItsOwn) {
  ProgressTable table;
  int lookups = 0;
  auto counted = [&] { ++lookups; return std::string("honest"); };
  table.Merge(Record("a", 3, 7), counted);
  table.Merge(Record("a", 4, 7), counted);
  EXPECT_EQ(table.Merge(Record("a", 99, 8), Named("rogue")), Change::kNewRun);
  EXPECT_EQ(lookups, 1);   // once per new row, not per record
  EXPECT_EQ(table.runs().at("a").generation, 4);   // the first writer's, not the forged one
  ASSERT_EQ(table.rows().size(), 2u);
  EXPECT_EQ(table.rows().at({"a", 8}).writer, "rogue");
  EXPECT_EQ(table.rows().at({"a", 7}).writer, "honest");
  EXPECT_TRUE(table.FromFirstWriter(Record("a", 5, 7)));
  EXPECT_FALSE(table.FromFirstWriter(Record("a", 5, 8)));
}

}  // namespace
}  // namespace cgnp
