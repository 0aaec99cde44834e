// Target Rotation (thesis Section 7.2): robots at random places and headings turn towards a
// ball at the centre for a fixed time. The ball is a sensor that nothing touches. Scored by
// Eq. 7.2.
#include "scenarios/target_rotation.h"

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

// Robots start at least this far from the ball and from the walls.
constexpr double kBallClearance = 200;
constexpr double kWallClearance = 100;

sim::Pose RandomStart(Random& random) {
  using namespace sim::field;
  for (;;) {
    const sim::Pose pose{random.Uniform(-kHalfLength + kWallClearance, kHalfLength - kWallClearance),
                         random.Uniform(-kHalfWidth + kWallClearance, kHalfWidth - kWallClearance),
                         random.Uniform(0, 360)};
    if (std::hypot(pose.x_mm, pose.y_mm) >= kBallClearance) return pose;
  }
}

}  // namespace

std::vector<sim::Pose> RotationStarts(const pb::TargetRotation& r, std::uint64_t seed) {
  Random random(Random::Derive(seed, 0));
  std::vector<sim::Pose> starts;
  for (int i = 0; i < r.robots(); ++i) starts.push_back(RandomStart(random));
  return starts;
}

namespace {

Evaluation RunTargetRotation(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                             EpisodeRecorder* recorder) {
  if (!network) throw InputError("target rotation needs a network");
  const pb::TargetRotation& r = scenario.target_rotation();
  sim::SoccerWorld world(PlatformOf(scenario));
  const int ball = world.AddBall(0, 0, /*sensor=*/true, 0);
  std::vector<std::unique_ptr<Controller>> controllers;
  for (const sim::Pose& start : RotationStarts(r, seed))
    controllers.push_back(std::make_unique<Controller>(*network, world, world.AddRobot(start), ball));
  const long limit = std::lround(r.time_limit_s() / sim::kStepSeconds);
  std::vector<double> angle_sums(r.robots(), 0.0), final_angles(r.robots(), 0.0);
  for (long step = 0; step < limit; ++step) {
    TraceSink* trace = recorder ? recorder->trace() : nullptr;   // robot 0's
    for (size_t i = 0; i < controllers.size(); ++i) controllers[i]->Control(step, i == 0 ? trace : nullptr);
    world.Step();
    if (recorder) recorder->Frame(world);
    for (int i = 0; i < r.robots(); ++i) {
      final_angles[i] = std::fabs(controllers[i]->env().Read(var::kTargetAngle, pb::TARGET_BALL));
      angle_sums[i] += final_angles[i];
    }
  }
  std::vector<RotationRobot> scored;
  double final_sum = 0;
  for (int i = 0; i < r.robots(); ++i) {
    scored.push_back(RotationRobot{angle_sums[i] / limit / 180.0, final_angles[i] / 180.0});
    final_sum += final_angles[i];
  }
  const RotationScore score = ScoreRotation(scored);
  Evaluation e;
  e.fitness = score.fitness;
  using namespace rotation_metric;
  e.metrics = {{kRobots, static_cast<double>(r.robots())},
               {kFinalAngle, final_sum / r.robots()},
               {kAngleToBall, score.angle_to_ball},
               {kFinalPenalty, score.final_penalty},
               {kWorstRobot, score.worst_robot}};
  return e;
}

void Resolve(pb::Scenario& s, const Resolver& r) {
  using T = pb::TargetRotation;
  T& t = *s.mutable_target_rotation();
  r.Resolve(t, &T::robots, &T::set_robots, "target_rotation.robots", 40, 1, 1000);
  r.Resolve(t, &T::time_limit_s, &T::set_time_limit_s, "target_rotation.time_limit_s", 5.0, 0.1, 120.0);
}

std::string Describe(const pb::Scenario& s) {
  return "target_rotation: " + std::to_string(s.target_rotation().robots()) + " robots, " +
         Significant(s.target_rotation().time_limit_s()) + " s";
}

std::string Results(const Evaluation& e) {
  return ", final |angle to ball| " + Fixed(e.Metric(rotation_metric::kFinalAngle), 1) + "\u00b0 on average";
}

// The picture draws every robot.
EpisodePlan Episode(const pb::Scenario& s, bool /*all*/) {
  return {-1, std::nullopt, std::to_string(s.target_rotation().robots()) + " robots"};
}

ScenarioType MakeType() {
  using namespace rotation_metric;
  ScenarioType type;
  type.kind_case = pb::Scenario::kTargetRotation;
  type.name = "target_rotation";
  type.run = &RunTargetRotation;
  type.not_sliced = "every robot turns in one shared world";
  type.resolve = &Resolve;
  type.size = [](const pb::Scenario& s) { return ScenarioSize{kRobots, s.target_rotation().robots()}; };
  type.describe = &Describe;
  type.results = &Results;
  type.episode = &Episode;
  type.heldout_metrics = {kRobots, kFinalAngle};
  type.heldout_columns = {FitnessColumn(),
                          {"final mean |angle to ball| (\u00b0)", kFinalAngle, ReportColumn::Shown::kFixed, 2}};
  return type;
}

}  // namespace

const ScenarioType& TargetRotationType() {
  static const ScenarioType type = MakeType();
  return type;
}

}  // namespace cgnp
