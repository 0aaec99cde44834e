// The multi-behavioural keeper (thesis Section 7.4): the keeper starts anywhere in the left
// quarter with any heading and is never reset. Beyond the thesis: displacement events throw
// the keeper out of its area before a shot (the ball then waits `displacement_grace_s`), and
// time spent inside the goal can be penalised. Scored by Eq. 7.4.
#include "scenarios/goal_keeper.h"

#include <cmath>
#include <memory>

#include "scenarios/scenario_config.h"
#include "scenarios/shot_player.h"
#include "scenarios/shot_scenarios.h"
#include "sim/geometry.h"
#include "sim/sensors.h"
#include "util/input_error.h"
#include "util/number_text.h"
#include "util/random.h"

namespace cgnp {
namespace {

inline constexpr std::uint64_t kStartStream = 2;
inline constexpr std::uint64_t kDisplacementStream = 3;
inline constexpr std::uint64_t kEpisodeStartStream = 4;
// A displaced keeper lands at least this far from the keeper line.
constexpr double kMinDisplacement = 300;

// Anywhere in the left quarter of the field, any heading.
sim::Pose LeftQuarterPose(Random& random) {
  using namespace sim::field;
  const double margin = sim::robot::kHalfSize * M_SQRT2;
  return sim::Pose{random.Uniform(-kHalfLength + margin, -kHalfLength / 2),
                   random.Uniform(-kHalfWidth + margin, kHalfWidth - margin), random.Uniform(0, 360)};
}

sim::Pose DisplacedPose(Random& random, double line_x) {
  for (;;) {
    const sim::Pose pose = LeftQuarterPose(random);
    const sim::Point on_line = sim::sensing::NearestKeeperLinePoint(sim::Point{pose.x_mm, pose.y_mm}, line_x);
    if (std::hypot(pose.x_mm - on_line.x, pose.y_mm - on_line.y) >= kMinDisplacement) return pose;
  }
}

}  // namespace

bool KeeperBackInGoal(const sim::Pose& pose, double line_x, double distance, double angle) {
  const sim::Point on_line = sim::sensing::NearestKeeperLinePoint(sim::Point{pose.x_mm, pose.y_mm}, line_x);
  return std::hypot(pose.x_mm - on_line.x, pose.y_mm - on_line.y) <= distance &&
         std::fabs(sim::sensing::NormalizeDegrees(90.0 - pose.heading_deg)) <= angle;
}

sim::Pose KeeperStart(std::uint64_t seed) {
  Random start_random(Random::Derive(seed, kStartStream));
  return LeftQuarterPose(start_random);
}

sim::Pose KeeperEpisodeStart(std::uint64_t seed, int episode) {
  if (episode == 0) return KeeperStart(seed);
  Random start_random(Random::Derive(Random::Derive(seed, kEpisodeStartStream), static_cast<std::uint64_t>(episode)));
  return LeftQuarterPose(start_random);
}

std::vector<std::optional<sim::Pose>> KeeperDisplacements(const pb::GoalKeeper& g, std::uint64_t seed, double line_x) {
  Random displacement_random(Random::Derive(seed, kDisplacementStream));
  std::vector<std::optional<sim::Pose>> displaced(g.shots());
  for (std::optional<sim::Pose>& pose : displaced)
    if (g.displacement_probability() > 0 && displacement_random.Chance(g.displacement_probability()))
      pose = DisplacedPose(displacement_random, line_x);
  return displaced;
}

namespace {

Evaluation RunGoalKeeper(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                         EpisodeRecorder* recorder) {
  if (!network) throw InputError("the keeper scenario needs a network");
  const pb::GoalKeeper& g = scenario.goal_keeper();
  sim::SoccerWorld world(PlatformOf(scenario));
  world.AddRobot(KeeperStart(seed));
  world.AddBall(0, 0, /*sensor=*/false, 0);
  Controller keeper(*network, world, 0, 0);
  ShotTotals totals;
  ShotPlayer player(world, &keeper, g.shot(), g.recovery_distance_mm(), totals, recorder);
  const long grace = std::lround(g.displacement_grace_s() / sim::kStepSeconds);
  int displacements = 0, recoveries = 0;
  const double line_x = sim::sensing::KeeperLineX(world.platform());
  const std::vector<std::optional<sim::Pose>> displaced = KeeperDisplacements(g, seed, line_x);
  const std::vector<Shot> shots = DrawShots(g.shot(), g.shots(), Random::Derive(seed, kShotStream));
  const size_t episode_shots = static_cast<size_t>(g.episode_shots());
  for (size_t k = 0; k < shots.size(); ++k) {
    const Shot& shot = shots[k];
    if (episode_shots > 0 && k > 0 && k % episode_shots == 0) {
      sim::PlaceRobot(world.robot(0), KeeperEpisodeStart(seed, static_cast<int>(k / episode_shots)));
      keeper.Reset();
    }
    if (displaced[k]) {
      sim::PlaceRobot(world.robot(0), *displaced[k]);
      ++displacements;
      bool recovered = false;
      player.Hold(shot, grace, [&] {
        recovered = recovered || KeeperBackInGoal(sim::PoseOf(world.robot(0)), line_x, g.recovery_distance_mm(),
                                            g.recovery_angle_deg());
      });
      recoveries += recovered;
    }
    player.Play(shot);
  }
  Evaluation e;
  const double per_goal = g.goal_penalty() > 0 ? g.goal_penalty() : KeeperPenalties{}.per_goal;
  e.fitness = ScoreGoalKeeper(totals, {per_goal, g.goal_entry_penalty(), g.unrecovered_penalty(), displacements - recoveries});
  const double iterations = static_cast<double>(std::max(1L, totals.iterations));
  e.metrics = ShotMetrics(totals);
  using namespace keeper_metric;
  e.metrics.insert({{kDisplacements, static_cast<double>(displacements)},
                    {kRecoveries, static_cast<double>(recoveries)},
                    {kTimeInFront, totals.seconds_in_front},
                    {kSecondsInGoal, totals.seconds_in_goal},
                    {kMeanLineDistance, totals.line_distance_sum_mm / iterations},
                    {kMeanNorthAngle, totals.north_angle_sum_deg / iterations}});
  return e;
}

void Resolve(pb::Scenario& s, const Resolver& r) {
  using T = pb::GoalKeeper;
  T& t = *s.mutable_goal_keeper();
  r.Resolve(t, &T::shots, &T::set_shots, "goal_keeper.shots", 1000, 1, 1000000);
  ResolveShots(*t.mutable_shot(), "goal_keeper.", r);
  r.Resolve(t, &T::displacement_probability, &T::set_displacement_probability, "goal_keeper.displacement_probability", 0.0, 0.0, 1.0);
  r.Resolve(t, &T::has_displacement_grace_s, &T::displacement_grace_s, &T::set_displacement_grace_s, "goal_keeper.displacement_grace_s", 3.0, 0.0, 60.0);
  r.Resolve(t, &T::goal_entry_penalty, &T::set_goal_entry_penalty, "goal_keeper.goal_entry_penalty", 0.0, 0.0, 1e6);
  r.Resolve(t, &T::unrecovered_penalty, &T::set_unrecovered_penalty, "goal_keeper.unrecovered_penalty", 0.0, 0.0, 1e6);
  r.Resolve(t, &T::recovery_distance_mm, &T::set_recovery_distance_mm, "goal_keeper.recovery_distance_mm", 40.0, 1.0, 1000.0);
  r.Resolve(t, &T::recovery_angle_deg, &T::set_recovery_angle_deg, "goal_keeper.recovery_angle_deg", 15.0, 0.1, 180.0);
  r.Resolve(t, &T::episode_shots, &T::set_episode_shots, "goal_keeper.episode_shots", 0, 0, 1000000);
  // Left unset when unset, so that configs without it keep their hashes (and checkpoints).
  if (t.goal_penalty() != 0) r.Resolve(t, &T::goal_penalty, &T::set_goal_penalty, "goal_keeper.goal_penalty", 40.0, 1.0, 1e6);
}

std::string Describe(const pb::Scenario& s) {
  const pb::GoalKeeper& k = s.goal_keeper();
  std::string text = "goal_keeper: " + std::to_string(k.shots()) + " shots, each " + DescribeShots(k.shot()) +
                     (k.episode_shots() > 0 ? "; started afresh every " + std::to_string(k.episode_shots()) + " shots; "
                                            : "; never reset; ");
  if (k.displacement_probability() > 0)
    text += "displaced before " + Percent(k.displacement_probability(), 0) + " of the shots (" +
            Significant(k.displacement_grace_s()) + " s to get back within " +
            Significant(k.recovery_distance_mm()) + " mm of the keeper line and " +
            Significant(k.recovery_angle_deg()) + "\u00b0 of north; " + Significant(k.unrecovered_penalty()) +
            " per displacement it does not get back from)";
  else
    text += "no displacements";
  text += k.goal_entry_penalty() > 0 ? ", goal-entry penalty " + Significant(k.goal_entry_penalty()) + " per second"
                                     : ", no goal-entry penalty";
  return text;
}

std::string Results(const Evaluation& e) {
  using namespace keeper_metric;
  std::string text = ShotResults(e);
  if (e.Metric(kDisplacements) > 0)
    text += ", recovered " + Fixed(e.Metric(kRecoveries), 0) + " of " + Fixed(e.Metric(kDisplacements), 0) +
            " displacements";
  return text;
}

// The keeper plays on from shot to shot, without cuts. The n-th shot (and displacement)
// depends only on the seed and n, so the first shots of a shorter run are those of the
// full one: the picture records such a run.
EpisodePlan Episode(const pb::Scenario& s, bool all) {
  const int shots = s.goal_keeper().shots();
  const int shown = DrawnShotCount(shots, all);
  EpisodePlan plan{-1, std::nullopt, DrawnShots(shown, shots)};
  if (shown < shots) {
    plan.first = s;
    plan.first->mutable_goal_keeper()->set_shots(shown);
  }
  return plan;
}

ScenarioType MakeType() {
  using namespace keeper_metric;
  using Shown = ReportColumn::Shown;
  ScenarioType type;
  type.kind_case = pb::Scenario::kGoalKeeper;
  type.name = "goal_keeper";
  type.run = &RunGoalKeeper;
  type.not_sliced = "the keeper is never reset between shots";
  type.resolve = &Resolve;
  type.size = [](const pb::Scenario& s) { return ScenarioSize{shot_metric::kShots, s.goal_keeper().shots()}; };
  type.set_shots = [](pb::Scenario& s, int shots) { s.mutable_goal_keeper()->set_shots(shots); };
  type.mutable_shot = [](pb::Scenario& s) { return s.mutable_goal_keeper()->mutable_shot(); };
  type.set_episode_shots = [](pb::Scenario& s, int shots) { s.mutable_goal_keeper()->set_episode_shots(shots); };
  type.describe = &Describe;
  type.results = &Results;
  type.episode = &Episode;
  type.heldout_metrics = ShotHeldoutMetrics();
  type.main_rate = shot_metric::kSaveRate;
  type.heldout_metrics.insert(type.heldout_metrics.end(), {kTimeInFront, kDisplacements, kRecoveries});
  type.heldout_columns = ShotHeldoutColumns();
  type.heldout_columns.insert(type.heldout_columns.end(), {{"time in front (s)", kTimeInFront, Shown::kFixed, 1},
                                                           {"displacements", kDisplacements, Shown::kFixed, 0},
                                                           {"recoveries", kRecoveries, Shown::kFixed, 0},
                                                           FitnessColumn()});
  return type;
}

}  // namespace

const ScenarioType& GoalKeeperType() {
  static const ScenarioType type = MakeType();
  return type;
}

}  // namespace cgnp
