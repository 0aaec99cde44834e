// Target Rotation (thesis Section 7.2): robots at random places and headings turn towards a
// ball at the centre for a fixed time. The ball is a sensor that nothing touches. Scored by
// Eq. 7.2.
#include <cmath>
#include <memory>

#include "scenarios/controller.h"
#include "scenarios/objectives.h"
#include "scenarios/scenario_config.h"
#include "scenarios/scenario_runs.h"
#include "sim/geometry.h"
#include "util/input_error.h"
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

Evaluation RunTargetRotation(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                             EpisodeRecorder* recorder) {
  if (!network) throw InputError("target rotation needs a network");
  const pb::TargetRotation& r = scenario.target_rotation();
  sim::SoccerWorld world(PlatformOf(scenario));
  const int ball = world.AddBall(0, 0, /*sensor=*/true, 0);
  Random random(Random::Derive(seed, 0));
  std::vector<std::unique_ptr<Controller>> controllers;
  for (int i = 0; i < r.robots(); ++i) {
    const int robot = world.AddRobot(RandomStart(random));
    controllers.push_back(std::make_unique<Controller>(*network, world, robot, ball));
  }
  const long limit = std::lround(r.time_limit_s() / sim::kStepSeconds);
  std::vector<double> angle_sums(r.robots(), 0.0), final_angles(r.robots(), 0.0);
  for (long step = 0; step < limit; ++step) {
    for (auto& c : controllers) c->Control(step);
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
  e.metrics = {{"robots", static_cast<double>(r.robots())},
               {"final_abs_angle_deg_mean", final_sum / r.robots()},
               {"angle_to_ball", score.angle_to_ball},
               {"final_penalty", score.final_penalty},
               {"worst_robot", score.worst_robot}};
  return e;
}

}  // namespace cgnp
