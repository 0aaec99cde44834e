// Target Pursuit (thesis Section 7.1): robots from a grid of starts, each with four
// headings, pursue a ball; five tests with different ball positions. Every run is
// independent (a world of its own, with a sensor ball), so no robot disturbs another; a run
// ends at the robot's first touch of its ball or at the time limit. Scored by Eq. 7.1.
#include "scenarios/target_pursuit.h"

#include <cmath>
#include <memory>

#include "scenarios/controller.h"
#include "scenarios/objectives.h"
#include "scenarios/scenario_config.h"
#include "sim/geometry.h"
#include "util/input_error.h"
#include "util/number_text.h"
#include "util/random.h"

namespace cgnp {
namespace {

using sim::Point;
using sim::Pose;

// The five ball positions (Figure 7.2's numbers 1-5): the centre, then the four quarters.
constexpr Point kBallPositions[5] = {{0, 0}, {-550, -450}, {550, 450}, {-550, 450}, {550, -450}};
// A start closer than this to its ball moves away from it ("shuffled", Section 7.1.1).
constexpr double kMinStartDistance = 150;

}  // namespace

std::vector<PursuitStart> PursuitStarts(const pb::TargetPursuit& p, int test, std::uint64_t seed) {
  Random random(Random::Derive(seed, test));
  auto jitter = [&](double amount) { return seed == kDefaultSeed ? 0.0 : random.Uniform(-amount, amount); };
  Point ball = kBallPositions[test];
  ball.x += jitter(p.jitter_mm());
  ball.y += jitter(p.jitter_mm());
  std::vector<PursuitStart> runs;
  const double dx = 2 * sim::field::kHalfLength / p.columns(), dy = 2 * sim::field::kHalfWidth / p.rows();
  for (int c = 0; c < p.columns(); ++c)
    for (int r = 0; r < p.rows(); ++r)
      for (int h = 0; h < p.headings(); ++h) {
        Pose pose{-sim::field::kHalfLength + (c + 0.5) * dx + jitter(p.jitter_mm()),
                  -sim::field::kHalfWidth + (r + 0.5) * dy + jitter(p.jitter_mm()),
                  h * 360.0 / p.headings() + jitter(p.jitter_deg())};
        const double d = std::hypot(pose.x_mm - ball.x, pose.y_mm - ball.y);
        if (d < kMinStartDistance) {
          const double ux = d > 0 ? (pose.x_mm - ball.x) / d : 1.0, uy = d > 0 ? (pose.y_mm - ball.y) / d : 0.0;
          pose.x_mm = ball.x + ux * kMinStartDistance;
          pose.y_mm = ball.y + uy * kMinStartDistance;
        }
        runs.push_back(PursuitStart{pose, ball});
      }
  return runs;
}

namespace {

// What one robot's run measured, in raw units.
struct RobotTrack {
  long contact_step = -1;       // -1: never touched
  double last_angle = 0;        // |angle to ball| after the latest step
  double angle_sum = 0;
  double delta_sum = 0;
  long steps = 0;
};

// One robot's run, in a world of its own (robots in one world would cost Box2D a pair
// test for every two overlapping starts, every step): until it touches its ball or the
// time limit.
RobotTrack PursueOnce(Network& network, const PursuitStart& run, const sim::PlatformSettings& platform, long limit,
                      EpisodeRecorder* recorder) {
  sim::SoccerWorld world(platform);
  world.AddRobot(run.start);
  world.AddBall(run.ball.x, run.ball.y, /*sensor=*/true, 0);
  Controller controller(&network, world, 0, 0);
  RobotTrack t;
  t.last_angle = std::fabs(controller.env().Read(var::kTargetAngle, pb::TARGET_BALL));
  for (long step = 0; step < limit && t.contact_step < 0; ++step) {
    controller.Control(step, recorder ? recorder->trace() : nullptr);
    world.Step();
    if (recorder) recorder->Frame(world);
    const double angle = std::fabs(controller.env().Read(var::kTargetAngle, pb::TARGET_BALL));
    t.angle_sum += angle;
    t.delta_sum += std::max(0.0, angle - t.last_angle);
    t.last_angle = angle;
    ++t.steps;
    if (world.touched(0)) t.contact_step = step + 1;
  }
  if (recorder) recorder->Cut();
  return t;
}

// Runs per test: one per start and heading.
int RunsPerTest(const pb::TargetPursuit& p) { return p.columns() * p.rows() * p.headings(); }

// What a run leaves for the score (shot_blocks.h): Eq. 7.1's four terms, then the step of
// the first touch (-1: none). Every run is played in a world of its own with the network
// reset, so a run's record depends on nothing but the run.
constexpr size_t kRecordWidth = 5;

// The records of runs [block.begin, block.end) (all tests' runs numbered in play order; a
// block of the runs: EvaluateBlock checks).
std::vector<double> PursuitRecords(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                                   const ShotBlock& block, EpisodeRecorder* recorder) {
  if (!network) throw InputError("target pursuit needs a network");
  const pb::TargetPursuit& p = scenario.target_pursuit();
  const int per_test = RunsPerTest(p);
  const sim::PlatformSettings platform = PlatformOf(scenario);
  const long limit = std::lround(p.time_limit_s() / sim::kStepSeconds);
  // The largest turn the robot can make in one step, in degrees: both wheels at full speed.
  const double max_turn = 2 * platform.top_speed_mm_s / platform.wheel_track_mm * sim::kStepSeconds * 180 / M_PI;
  std::vector<double> records;
  records.reserve(kRecordWidth * block.size());
  Network copy(*network);   // one copy, reset for every run
  for (int test = block.begin / per_test; test * per_test < block.end; ++test) {
    const std::vector<PursuitStart> runs = PursuitStarts(p, test, seed);
    for (int i = std::max(0, block.begin - test * per_test); i < per_test && test * per_test + i < block.end; ++i) {
      const RobotTrack t = PursueOnce(copy, runs[i], platform, limit, recorder);
      const long steps = std::max(1L, t.steps);
      records.insert(records.end(), {static_cast<double>(t.contact_step < 0 ? limit : t.contact_step) / limit,
                                     t.last_angle / 180.0, t.angle_sum / steps / 180.0,
                                     std::min(1.0, t.delta_sum / steps / max_turn),
                                     static_cast<double>(t.contact_step)});
    }
  }
  return records;
}

Evaluation ReducePursuit(const pb::Scenario& scenario, const std::vector<double>& records) {
  const pb::TargetPursuit& p = scenario.target_pursuit();
  const size_t runs = static_cast<size_t>(RunsPerTest(p)) * p.ball_positions();
  if (records.size() != kRecordWidth * runs)
    throw InputError("target pursuit: " + std::to_string(records.size()) + " record values for " +
                     std::to_string(runs) + " runs of " + std::to_string(kRecordWidth));
  std::vector<PursuitRobot> scored;
  int reached = 0;
  double reach_time_sum = 0;
  for (size_t r = 0; r < runs; ++r) {
    const double* v = &records[kRecordWidth * r];
    scored.push_back(PursuitRobot{v[0], v[1], v[2], v[3]});
    const long contact_step = std::lround(v[4]);
    if (contact_step >= 0) {
      ++reached;
      reach_time_sum += contact_step * sim::kStepSeconds;
    }
  }
  const PursuitScore score = ScorePursuit(scored);
  Evaluation e;
  e.fitness = score.fitness;
  using namespace pursuit_metric;
  e.metrics = {{kRuns, static_cast<double>(scored.size())},
               {kReached, static_cast<double>(reached)},
               {kReachedShare, static_cast<double>(reached) / scored.size()},
               {kMeanTimeToReach, reached ? reach_time_sum / reached : 0.0},
               {kCollisionIteration, score.collision_iteration},
               {kCollisionAngle, score.collision_angle},
               {kAngleToBall, score.angle_to_ball},
               {kAngleDelta, score.angle_delta},
               {kWorstRobot, score.worst_robot}};
  return e;
}

Evaluation RunTargetPursuit(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                            EpisodeRecorder* recorder) {
  const pb::TargetPursuit& p = scenario.target_pursuit();
  const ShotBlock every_run{0, RunsPerTest(p) * p.ball_positions()};
  return ReducePursuit(scenario, PursuitRecords(network, scenario, seed, every_run, recorder));
}

void Resolve(pb::Scenario& s, const Resolver& r) {
  using T = pb::TargetPursuit;
  T& t = *s.mutable_target_pursuit();
  r.Resolve(t, &T::columns, &T::set_columns, "target_pursuit.columns", 6, 1, 20);
  r.Resolve(t, &T::rows, &T::set_rows, "target_pursuit.rows", 4, 1, 20);
  r.Resolve(t, &T::headings, &T::set_headings, "target_pursuit.headings", 4, 1, 36);
  r.Resolve(t, &T::ball_positions, &T::set_ball_positions, "target_pursuit.ball_positions", 5, 1, 5);
  r.Resolve(t, &T::time_limit_s, &T::set_time_limit_s, "target_pursuit.time_limit_s", 8.0, 0.1, 120.0);
  r.Resolve(t, &T::has_jitter_mm, &T::jitter_mm, &T::set_jitter_mm, "target_pursuit.jitter_mm", 60.0, 0.0, 150.0);
  r.Resolve(t, &T::has_jitter_deg, &T::jitter_deg, &T::set_jitter_deg, "target_pursuit.jitter_deg", 20.0, 0.0, 45.0);
}

std::string Describe(const pb::Scenario& s) {
  const pb::TargetPursuit& p = s.target_pursuit();
  return "target_pursuit: " + std::to_string(p.columns()) + " \u00d7 " + std::to_string(p.rows()) +
         " starts \u00d7 " + std::to_string(p.headings()) + " headings, " + std::to_string(p.ball_positions()) +
         " ball positions (" + std::to_string(RunsPerTest(p) * p.ball_positions()) + " runs), " +
         Significant(p.time_limit_s()) + " s each; seeds other than 0 jitter starts by up to " +
         Significant(p.jitter_mm()) + " mm and " + Significant(p.jitter_deg()) + "\u00b0";
}

std::string Results(const Evaluation& e) {
  using namespace pursuit_metric;
  return ", reached " + Fixed(e.Metric(kReached), 0) + " of " + Fixed(e.Metric(kRuns), 0) + " (mean time " +
         Fixed(e.Metric(kMeanTimeToReach), 2) + " s)";
}

// The picture draws the first test's runs.
EpisodePlan Episode(const pb::Scenario& s, bool /*all*/) {
  const pb::TargetPursuit& p = s.target_pursuit();
  return {RunsPerTest(p), std::nullopt,
          "test 1 of " + std::to_string(p.ball_positions()) + ": " + std::to_string(RunsPerTest(p)) + " runs"};
}

ScenarioType MakeType() {
  using namespace pursuit_metric;
  using Shown = ReportColumn::Shown;
  ScenarioType type;
  type.kind_case = pb::Scenario::kTargetPursuit;
  type.name = "target_pursuit";
  type.run = &RunTargetPursuit;
  type.run_block = [](const Network* network, const pb::Scenario& s, std::uint64_t seed, const ShotBlock& block) {
    return PursuitRecords(network, s, seed, block, nullptr);
  };
  type.reduce_blocks = &ReducePursuit;
  type.resolve = &Resolve;
  type.size = [](const pb::Scenario& s) {
    return ScenarioSize{kRuns, RunsPerTest(s.target_pursuit()) * s.target_pursuit().ball_positions()};
  };
  type.describe = &Describe;
  type.results = &Results;
  type.episode = &Episode;
  type.heldout_metrics = {kRuns, kReached, kReachedShare, kMeanTimeToReach};
  type.heldout_columns = {FitnessColumn(),
                          {"reached", kReachedShare, Shown::kPercent, 1, kRuns},
                          {"mean time to reach (s)", kMeanTimeToReach, Shown::kFixed, 2}};
  return type;
}

}  // namespace

const ScenarioType& TargetPursuitType() {
  static const ScenarioType type = MakeType();
  return type;
}

}  // namespace cgnp
