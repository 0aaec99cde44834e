// Target Pursuit (thesis Section 7.1): robots from a grid of starts, each with four
// headings, pursue a ball; five tests with different ball positions. Every run is
// independent (a world of its own, with a sensor ball), so no robot disturbs another; a run
// ends at the robot's first touch of its ball or at the time limit. Scored by Eq. 7.1.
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

using sim::Point;
using sim::Pose;

// The five ball positions (Figure 7.2's numbers 1-5): the centre, then the four quarters.
constexpr Point kBallPositions[5] = {{0, 0}, {-550, -450}, {550, 450}, {-550, 450}, {550, -450}};
// A start closer than this to its ball moves away from it ("shuffled", Section 7.1.1).
constexpr double kMinStartDistance = 150;

struct Run {
  Pose start;
  Point ball;
};

std::vector<Run> Runs(const pb::TargetPursuit& p, int test, std::uint64_t seed) {
  Random random(Random::Derive(seed, test));
  auto jitter = [&](double amount) { return seed == kDefaultSeed ? 0.0 : random.Uniform(-amount, amount); };
  Point ball = kBallPositions[test];
  ball.x += jitter(p.jitter_mm());
  ball.y += jitter(p.jitter_mm());
  std::vector<Run> runs;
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
        runs.push_back(Run{pose, ball});
      }
  return runs;
}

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
RobotTrack PursueOnce(Network& network, const Run& run, const sim::PlatformSettings& platform, long limit,
                      EpisodeRecorder* recorder) {
  sim::SoccerWorld world(platform);
  world.AddRobot(run.start);
  world.AddBall(run.ball.x, run.ball.y, /*sensor=*/true, 0);
  Controller controller(&network, world, 0, 0);
  RobotTrack t;
  t.last_angle = std::fabs(controller.env().Read(var::kTargetAngle, pb::TARGET_BALL));
  for (long step = 0; step < limit && t.contact_step < 0; ++step) {
    controller.Control(step);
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

}  // namespace

Evaluation RunTargetPursuit(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                            EpisodeRecorder* recorder) {
  if (!network) throw InputError("target pursuit needs a network");
  const pb::TargetPursuit& p = scenario.target_pursuit();
  const sim::PlatformSettings platform = PlatformOf(scenario);
  const long limit = std::lround(p.time_limit_s() / sim::kStepSeconds);
  // The largest turn the robot can make in one step, in degrees: both wheels at full speed.
  const double max_turn = 2 * platform.top_speed_mm_s / platform.wheel_track_mm * sim::kStepSeconds * 180 / M_PI;
  std::vector<PursuitRobot> scored;
  int reached = 0;
  double reach_time_sum = 0;
  Network copy(*network);   // one copy, reset for every run
  for (int test = 0; test < p.ball_positions(); ++test)
    for (const Run& run : Runs(p, test, seed)) {
      const RobotTrack t = PursueOnce(copy, run, platform, limit, recorder);
      const long steps = std::max(1L, t.steps);
      scored.push_back(PursuitRobot{
          static_cast<double>(t.contact_step < 0 ? limit : t.contact_step) / limit,
          t.last_angle / 180.0,
          t.angle_sum / steps / 180.0,
          std::min(1.0, t.delta_sum / steps / max_turn)});
      if (t.contact_step >= 0) {
        ++reached;
        reach_time_sum += t.contact_step * sim::kStepSeconds;
      }
    }
  const PursuitScore score = ScorePursuit(scored);
  Evaluation e;
  e.fitness = score.fitness;
  e.metrics = {{"runs", static_cast<double>(scored.size())},
               {"reached", static_cast<double>(reached)},
               {"reached_share", static_cast<double>(reached) / scored.size()},
               {"mean_time_to_reach_s", reached ? reach_time_sum / reached : 0.0},
               {"collision_iteration", score.collision_iteration},
               {"collision_angle", score.collision_angle},
               {"angle_to_ball", score.angle_to_ball},
               {"angle_delta", score.angle_delta},
               {"worst_robot", score.worst_robot}};
  return e;
}

}  // namespace cgnp
