// Goal Defending (thesis Section 7.3): the keeper starts in the middle of the left goal area
// facing north (or near it, with a start spread) and is reset, network and all, before every
// shot, each shot in a world of its own. Scored by Eq. 7.3.
#include "scenarios/goal_defending.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "scenarios/scenario_config.h"
#include "scenarios/shot_player.h"
#include "scenarios/shot_scenarios.h"
#include "sim/geometry.h"
#include "sim/sensors.h"
#include "util/input_error.h"
#include "util/number_text.h"
#include "util/random.h"

namespace cgnp {

sim::Pose DefendingKeeperStart(const sim::PlatformSettings& platform) {
  return sim::Pose{sim::sensing::KeeperLineX(platform), 0, 90};
}

namespace {

inline constexpr std::uint64_t kStartSpreadStream = 2;

double Offset(double half_width, Random& random) { return half_width > 0 ? random.Uniform(-half_width, half_width) : 0.0; }

}  // namespace

// The spread's draws come from a stream of their own, so that the shots stay those of a
// scenario without one.
std::vector<sim::Pose> DefendingKeeperStarts(const pb::Scenario& scenario, std::uint64_t seed) {
  const pb::GoalDefending& g = scenario.goal_defending();
  const pb::StartSpread& spread = g.start_spread();
  const sim::Pose nominal = DefendingKeeperStart(PlatformOf(scenario));
  Random random(Random::Derive(seed, kStartSpreadStream));
  std::vector<sim::Pose> starts(static_cast<size_t>(std::max(0, g.shots())), nominal);
  for (sim::Pose& start : starts) {
    start.x_mm += Offset(spread.across_mm(), random);
    start.y_mm += Offset(spread.along_mm(), random);
    start.heading_deg += Offset(spread.heading_deg(), random);
  }
  return starts;
}

namespace {

// What a shot leaves for the score (shot_blocks.h): its ShotTotals, in the order below.
// Every shot is played in a world of its own, with the network reset and its control steps
// counted from the shot's first step, so a shot's record depends on nothing but the shot,
// and the evaluation sums the records in shot order whether they come from one call or many.
constexpr size_t kShotRecordWidth = 11;

void AppendRecord(const ShotTotals& t, std::vector<double>& records) {
  records.insert(records.end(), {static_cast<double>(t.saves), static_cast<double>(t.goals),
                                 static_cast<double>(t.timeouts), static_cast<double>(t.touched_then_scored),
                                 t.saved_distance_sum_mm, static_cast<double>(t.iterations),
                                 t.intercept_distance_sum_mm, t.line_distance_sum_mm, t.north_angle_sum_deg,
                                 t.seconds_in_goal, t.seconds_in_front});
}

void AddRecord(const double* v, ShotTotals& t) {
  ++t.shots;
  t.saves += static_cast<int>(v[0]);
  t.goals += static_cast<int>(v[1]);
  t.timeouts += static_cast<int>(v[2]);
  t.touched_then_scored += static_cast<int>(v[3]);
  t.saved_distance_sum_mm += v[4];
  t.iterations += std::lround(v[5]);
  t.intercept_distance_sum_mm += v[6];
  t.line_distance_sum_mm += v[7];
  t.north_angle_sum_deg += v[8];
  t.seconds_in_goal += v[9];
  t.seconds_in_front += v[10];
}

// One shot from `start` in a fresh world; `keeper` (null: no keeper) is reset first.
ShotTotals PlayShot(Network* keeper, const sim::PlatformSettings& platform, const pb::ShotDistribution& distribution,
                    const Shot& shot, const sim::Pose& start, EpisodeRecorder* recorder) {
  sim::SoccerWorld world(platform);
  std::optional<Controller> controller;
  if (keeper) world.AddRobot(start);
  world.AddBall(0, 0, /*sensor=*/false, 0);
  if (keeper) controller.emplace(keeper, world, 0, 0);
  ShotTotals totals;
  ShotPlayer player(world, controller ? &*controller : nullptr, distribution, 0, totals, recorder);
  player.Play(shot);
  if (recorder) recorder->Cut();
  return totals;
}

// The records of shots [block.begin, block.end) (a block of the shots: EvaluateBlock checks).
std::vector<double> DefendingRecords(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                                     const ShotBlock& block, EpisodeRecorder* recorder) {
  const pb::GoalDefending& g = scenario.goal_defending();
  const sim::PlatformSettings platform = PlatformOf(scenario);
  const std::vector<sim::Pose> starts = DefendingKeeperStarts(scenario, seed);
  const std::vector<Shot> shots = DrawShots(g.shot(), g.shots(), Random::Derive(seed, kShotStream));
  std::optional<Network> copy;   // one copy, reset for every shot
  if (network) copy.emplace(*network);
  std::vector<double> records;
  records.reserve(kShotRecordWidth * block.size());
  for (int k = block.begin; k < block.end; ++k)
    AppendRecord(PlayShot(copy ? &*copy : nullptr, platform, g.shot(), shots[k], starts[k], recorder), records);
  return records;
}

Evaluation ReduceDefending(const pb::Scenario& scenario, const std::vector<double>& records) {
  const size_t shots = static_cast<size_t>(scenario.goal_defending().shots());
  if (records.size() != kShotRecordWidth * shots)
    throw InputError("goal defending: " + std::to_string(records.size()) + " record values for " +
                     std::to_string(shots) + " shots of " + std::to_string(kShotRecordWidth));
  ShotTotals totals;
  totals.touched_then_scored_measured = scenario.goal_defending().shot().outcome_rule() == pb::ShotDistribution::STRICT;
  for (size_t k = 0; k < shots; ++k) AddRecord(&records[kShotRecordWidth * k], totals);
  Evaluation e;
  e.fitness = ScoreGoalDefending(totals);
  e.metrics = ShotMetrics(totals);
  e.metrics[defending_metric::kSavedDistanceSum] = totals.saved_distance_sum_mm;
  return e;
}

Evaluation RunGoalDefending(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                            EpisodeRecorder* recorder) {
  const ShotBlock every_shot{0, scenario.goal_defending().shots()};
  return ReduceDefending(scenario, DefendingRecords(network, scenario, seed, every_shot, recorder));
}

void Resolve(pb::Scenario& s, const Resolver& r) {
  using T = pb::GoalDefending;
  T& t = *s.mutable_goal_defending();
  r.Resolve(t, &T::shots, &T::set_shots, "goal_defending.shots", 1000, 1, 1000000);
  ResolveShots(*t.mutable_shot(), "goal_defending.", r);
  if (!t.has_start_spread()) return;  // left out, as every scenario before it was
  using S = pb::StartSpread;
  S& spread = *t.mutable_start_spread();
  r.Resolve(spread, &S::across_mm, &S::set_across_mm, "goal_defending.start_spread.across_mm", 0.0, 0.0, 75.0);
  r.Resolve(spread, &S::along_mm, &S::set_along_mm, "goal_defending.start_spread.along_mm", 0.0, 0.0, 200.0);
  r.Resolve(spread, &S::heading_deg, &S::set_heading_deg, "goal_defending.start_spread.heading_deg", 0.0, 0.0, 180.0);
}

std::string Describe(const pb::Scenario& s) {
  const pb::GoalDefending& g = s.goal_defending();
  const pb::StartSpread& spread = g.start_spread();
  std::string text = "goal_defending: " + std::to_string(g.shots()) + " shots, each " + DescribeShots(g.shot()) +
                     "; the keeper reset before every shot";
  if (spread.across_mm() > 0 || spread.along_mm() > 0 || spread.heading_deg() > 0)
    text += " to within " + Significant(spread.across_mm()) + " mm across and " + Significant(spread.along_mm()) +
            " mm along the keeper line's middle, and " + Significant(spread.heading_deg()) + "\u00b0 of north";
  return text;
}

// Shots end in cuts: the picture records until the last drawn one's.
EpisodePlan Episode(const pb::Scenario& s, bool all) {
  const int shots = s.goal_defending().shots();
  const int shown = DrawnShotCount(shots, all);
  return {shown, std::nullopt, DrawnShots(shown, shots)};
}

ScenarioType MakeType() {
  ScenarioType type;
  type.kind_case = pb::Scenario::kGoalDefending;
  type.name = "goal_defending";
  type.run = &RunGoalDefending;
  type.run_block = [](const Network* network, const pb::Scenario& s, std::uint64_t seed, const ShotBlock& block) {
    return DefendingRecords(network, s, seed, block, nullptr);
  };
  type.reduce_blocks = &ReduceDefending;
  type.resolve = &Resolve;
  type.size = [](const pb::Scenario& s) { return ScenarioSize{shot_metric::kShots, s.goal_defending().shots()}; };
  type.set_shots = [](pb::Scenario& s, int shots) { s.mutable_goal_defending()->set_shots(shots); };
  type.mutable_shot = [](pb::Scenario& s) { return s.mutable_goal_defending()->mutable_shot(); };
  type.describe = &Describe;
  type.results = &ShotResults;
  type.episode = &Episode;
  type.heldout_metrics = ShotHeldoutMetrics();
  type.main_rate = shot_metric::kSaveRate;
  type.heldout_columns = ShotHeldoutColumns();
  type.heldout_columns.push_back(FitnessColumn());
  return type;
}

}  // namespace

const ScenarioType& GoalDefendingType() {
  static const ScenarioType type = MakeType();
  return type;
}

}  // namespace cgnp
