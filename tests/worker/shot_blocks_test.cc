// Shot slices (worker/scenarios/shot_blocks.h, task/shot_block.h): runs evaluated in blocks
// and reduced in run order give the whole evaluation bit for bit; scenarios whose runs share
// state refuse to be sliced.
#include "scenarios/shot_blocks.h"

#include <gtest/gtest.h>

#include <cstring>

#include "cgnp/network_io.h"
#include "scenarios/scenario_config.h"
#include "util/input_error.h"

namespace cgnp {
namespace {

std::string SourcePath(const std::string& relative) { return std::string(CGNP_SOURCE_DIR) + "/" + relative; }

// A small pursuit: 3 x 2 starts x 2 headings x 2 ball positions = 24 runs of 2 s.
pb::Scenario SmallPursuit() {
  pb::Scenario s = LoadScenario(SourcePath("configs/scenarios/target_pursuit.textproto"));
  pb::TargetPursuit& p = *s.mutable_target_pursuit();
  p.set_columns(3);
  p.set_rows(2);
  p.set_headings(2);
  p.set_ball_positions(2);
  p.set_time_limit_s(2);
  return s;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(ShotBlockTest, SplitRunsCutsContiguousBlocksTheLargerFirst) {
  EXPECT_EQ(SplitRuns(8, 3), (std::vector<ShotBlock>{{0, 3}, {3, 6}, {6, 8}}));
  EXPECT_EQ(SplitRuns(5, 1), (std::vector<ShotBlock>{{0, 5}}));
  EXPECT_EQ(SplitRuns(3, 7), (std::vector<ShotBlock>{{0, 1}, {1, 2}, {2, 3}})) << "never an empty block";
  for (int runs : {1, 24, 480})
    for (int k : {1, 2, 3, 7, 256}) {
      int next = 0;
      for (const ShotBlock& b : SplitRuns(runs, k)) {
        EXPECT_EQ(b.begin, next);
        EXPECT_GT(b.size(), 0);
        next = b.end;
      }
      EXPECT_EQ(next, runs);
    }
}

// For K = 1, 2, 3, 7 and the run count, on the grid and with jitter, for two networks.
TEST(ShotBlocksTest, PursuitInBlocksReducesToTheWholeEvaluationBitForBit) {
  const pb::Scenario scenario = SmallPursuit();
  ASSERT_TRUE(HasIndependentRuns(scenario));
  const int runs = IndependentRunCount(scenario);
  ASSERT_EQ(runs, 24);
  for (const char* file : {"configs/networks/fuzzy_pursuit.textproto", "configs/thesis/appendix_a_target_pursuit.xml"}) {
    const auto network = LoadNetwork(SourcePath(file));
    for (std::uint64_t seed : {kDefaultSeed, std::uint64_t{7}}) {
      const Evaluation whole = Evaluate(network.get(), scenario, seed);
      for (int k : {1, 2, 3, 7, runs}) {
        std::vector<double> records;
        for (const ShotBlock& block : SplitRuns(runs, k)) {
          const std::vector<double> part = EvaluateBlock(network.get(), scenario, seed, block);   // a fresh copy each
          records.insert(records.end(), part.begin(), part.end());
        }
        const Evaluation sliced = ReduceBlocks(scenario, records);
        EXPECT_TRUE(SameBits(sliced.fitness, whole.fitness)) << file << " seed " << seed << " K " << k;
        ASSERT_EQ(sliced.metrics.size(), whole.metrics.size());
        for (const auto& [name, value] : whole.metrics)
          EXPECT_TRUE(SameBits(sliced.metrics.at(name), value)) << file << " " << name << " K " << k;
      }
    }
  }
}

TEST(ShotBlocksTest, ABlockOutsideTheRunsOrRecordsOfTheWrongLengthAreRefused) {
  const pb::Scenario scenario = SmallPursuit();
  const auto network = LoadNetwork(SourcePath("configs/networks/fuzzy_pursuit.textproto"));
  EXPECT_THROW(EvaluateBlock(network.get(), scenario, 0, {20, 25}), InputError);
  EXPECT_THROW(EvaluateBlock(network.get(), scenario, 0, {3, 3}), InputError);
  EXPECT_THROW(ReduceBlocks(scenario, std::vector<double>(7, 0.0)), InputError);
}

// The keeper (never reset), rotation (one world) and goal defending (one world, running
// totals) are not sliced, and say why.
TEST(ShotBlocksTest, ScenariosWhoseRunsShareStateAreNotSliced) {
  for (const char* name : {"goal_keeper", "target_rotation", "goal_defending"}) {
    const pb::Scenario s = LoadScenario(SourcePath(std::string("configs/scenarios/") + name + ".textproto"));
    EXPECT_FALSE(HasIndependentRuns(s)) << name;
    EXPECT_NE(WhyNotSliceable(s).find(name), std::string::npos) << WhyNotSliceable(s);
    EXPECT_THROW(EvaluateBlock(nullptr, s, 0, {0, 1}), InputError) << name;
    EXPECT_THROW(IndependentRunCount(s), InputError) << name;
  }
}

}  // namespace
}  // namespace cgnp
