// Shot slices (worker/scenarios/shot_blocks.h, task/shot_block.h): runs (pursuit) and shots
// (goal defending) evaluated in blocks and reduced in run order give the whole evaluation bit
// for bit; scenarios whose runs share state refuse to be sliced.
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

// A small Goal Defending under the strict rule, with the start spread: 20 shots.
pb::Scenario SmallDefending() {
  pb::Scenario s = LoadScenario(SourcePath("configs/scenarios/goal_defending_spread.textproto"));
  s.mutable_goal_defending()->set_shots(20);
  s.mutable_goal_defending()->mutable_shot()->set_outcome_rule(pb::ShotDistribution::STRICT);
  return s;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every K's blocks, evaluated one by one (a fresh copy of the network each) and reduced, give
// `network`'s whole evaluation bit for bit.
void ExpectBlocksReduceToTheWhole(const pb::Scenario& scenario, const Network* network, std::uint64_t seed,
                                  const std::string& what) {
  const Evaluation whole = Evaluate(network, scenario, seed);
  const int runs = IndependentRunCount(scenario);
  for (int k : {1, 2, 3, 7, runs}) {
    std::vector<double> records;
    for (const ShotBlock& block : SplitRuns(runs, k)) {
      const std::vector<double> part = EvaluateBlock(network, scenario, seed, block);
      records.insert(records.end(), part.begin(), part.end());
    }
    const Evaluation sliced = ReduceBlocks(scenario, records);
    EXPECT_TRUE(SameBits(sliced.fitness, whole.fitness)) << what << " seed " << seed << " K " << k;
    ASSERT_EQ(sliced.metrics.size(), whole.metrics.size());
    for (const auto& [name, value] : whole.metrics)
      EXPECT_TRUE(SameBits(sliced.metrics.at(name), value)) << what << " " << name << " K " << k;
  }
}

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
    for (std::uint64_t seed : {kDefaultSeed, std::uint64_t{7}}) ExpectBlocksReduceToTheWhole(scenario, network.get(), seed, file);
  }
}

// Goal Defending plays every shot in a world of its own: for the Pong keeper and the stage's
// template, and with no keeper at all.
TEST(ShotBlocksTest, GoalDefendingInBlocksReducesToTheWholeEvaluationBitForBit) {
  const pb::Scenario scenario = SmallDefending();
  ASSERT_TRUE(HasIndependentRuns(scenario));
  ASSERT_EQ(IndependentRunCount(scenario), 20);
  for (const char* file : {"configs/networks/pong_keeper.textproto", "configs/networks/goal_defending.textproto"}) {
    const auto network = LoadNetwork(SourcePath(file));
    for (std::uint64_t seed : {kDefaultSeed, std::uint64_t{7}}) ExpectBlocksReduceToTheWhole(scenario, network.get(), seed, file);
  }
  ExpectBlocksReduceToTheWhole(scenario, nullptr, 3, "no keeper");
}

// A shot's outcome depends on that shot alone: the last shot of 20, evaluated as a block of
// one, is what it is in the whole run (which ShotPlayer could not promise in a shared world).
TEST(ShotBlocksTest, AGoalDefendingShotIsTheSameAloneAsAfterTheOthers) {
  const pb::Scenario scenario = SmallDefending();
  const auto network = LoadNetwork(SourcePath("configs/networks/goal_defending.textproto"));
  const std::vector<double> all = EvaluateBlock(network.get(), scenario, 5, {0, 20});
  const std::vector<double> last = EvaluateBlock(network.get(), scenario, 5, {19, 20});
  ASSERT_EQ(all.size() % 20, 0u);
  const size_t width = all.size() / 20;
  ASSERT_EQ(last.size(), width);
  for (size_t i = 0; i < width; ++i) EXPECT_TRUE(SameBits(all[19 * width + i], last[i])) << "value " << i;
}

TEST(ShotBlocksTest, ABlockOutsideTheRunsOrRecordsOfTheWrongLengthAreRefused) {
  const pb::Scenario scenario = SmallPursuit();
  const auto network = LoadNetwork(SourcePath("configs/networks/fuzzy_pursuit.textproto"));
  EXPECT_THROW(EvaluateBlock(network.get(), scenario, 0, {20, 25}), InputError);
  EXPECT_THROW(EvaluateBlock(network.get(), scenario, 0, {3, 3}), InputError);
  EXPECT_THROW(ReduceBlocks(scenario, std::vector<double>(7, 0.0)), InputError);
  const pb::Scenario defending = SmallDefending();
  EXPECT_THROW(EvaluateBlock(network.get(), defending, 0, {15, 21}), InputError);
  EXPECT_THROW(ReduceBlocks(defending, std::vector<double>(7, 0.0)), InputError);
}

// The keeper (never reset) and rotation (one world) are not sliced, and say why.
TEST(ShotBlocksTest, ScenariosWhoseRunsShareStateAreNotSliced) {
  for (const char* name : {"goal_keeper", "target_rotation"}) {
    const pb::Scenario s = LoadScenario(SourcePath(std::string("configs/scenarios/") + name + ".textproto"));
    EXPECT_FALSE(HasIndependentRuns(s)) << name;
    EXPECT_NE(WhyNotSliceable(s).find(name), std::string::npos) << WhyNotSliceable(s);
    EXPECT_THROW(EvaluateBlock(nullptr, s, 0, {0, 1}), InputError) << name;
    EXPECT_THROW(IndependentRunCount(s), InputError) << name;
  }
}

}  // namespace
}  // namespace cgnp
