// The frame log (`cgnp-worker eval --frames`): one row per body and step, read back as CSV,
// and an evaluation it records is the evaluation without it.
#include "scenarios/frame_log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cgnp/network_io.h"
#include "scenarios/evaluation.h"
#include "scenarios/scenario_config.h"

namespace cgnp {
namespace {

std::string SourcePath(const std::string& relative) { return std::string(CGNP_SOURCE_DIR) + "/" + relative; }

std::vector<std::vector<std::string>> Rows(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> cells;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

class FrameLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = LoadScenario(SourcePath("configs/scenarios/goal_defending.textproto"));
    scenario_.mutable_goal_defending()->set_shots(3);
    network_ = LoadNetwork(SourcePath("configs/networks/pong_keeper.textproto"));
  }
  pb::Scenario scenario_;
  std::unique_ptr<Network> network_;
};

TEST_F(FrameLogTest, RecordingChangesNothingInTheEvaluation) {
  FrameLog log;
  const Evaluation recorded = Evaluate(network_.get(), scenario_, 5, &log);
  const Evaluation plain = Evaluate(network_.get(), scenario_, 5);
  EXPECT_EQ(recorded.fitness, plain.fitness);
  EXPECT_EQ(recorded.metrics, plain.metrics);
  EXPECT_GT(log.frames(), 60);
}

TEST_F(FrameLogTest, EveryStepHasARobotRowAndABallRowOfTenCells) {
  FrameLog log;
  Evaluate(network_.get(), scenario_, 5, &log);
  const auto rows = Rows(log.csv());
  ASSERT_EQ(rows.size(), static_cast<size_t>(1 + 2 * log.frames()));
  EXPECT_EQ(rows[0][0], "step");
  EXPECT_EQ(rows[0].size(), 10u);
  for (size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 10u) << "row " << i;
    EXPECT_EQ(rows[i][0], std::to_string((i - 1) / 2));
    EXPECT_EQ(rows[i][1], i % 2 ? "robot" : "ball");
    EXPECT_EQ(rows[i][5].empty(), i % 2 == 0) << "balls have no heading, robots have one";
  }
}

TEST_F(FrameLogTest, TheRobotStartsOnTheKeeperLineFacingNorthAndTheBallMoves) {
  FrameLog log;
  Evaluate(network_.get(), scenario_, 5, &log);
  const auto rows = Rows(log.csv());
  // Goal Defending's keeper starts mid-line (75 mm in front of the goal line), facing north
  // (90 degrees); the first row is after the first step, in which the Pong keeper drives at
  // most 1000 mm/s / 60 along the line.
  EXPECT_NEAR(std::stod(rows[1][3]), -1100 + 75, 1);
  EXPECT_NEAR(std::stod(rows[1][4]), 0, 1000.0 / 60 + 1);
  EXPECT_NEAR(std::stod(rows[1][5]), 90, 1);
  // The ball is shot towards the left goal: it moves west in its first steps.
  EXPECT_LT(std::stod(rows[2 + 2 * 5][6]), -100);
}

}  // namespace
}  // namespace cgnp
