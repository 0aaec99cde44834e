#include "scenarios/shot_player.h"

#include <algorithm>
#include <cmath>

#include "sim/ball.h"
#include "sim/geometry.h"

namespace cgnp {
namespace {

// Closest robot-ball distances in saves count up to this (Section 7.3.2: it keeps a save
// cheaper than a goal).
constexpr double kMaxSavedDistance = 1000;

// Margins for BallCannotScore: Box2D's position correction can move a body by a little
// beyond its velocity, and the keeper's outline is a 75 mm square with a 1 mm skin.
constexpr double kTravelMarginMm = 10;
constexpr double kKeeperReachMm = sim::robot::kHalfSize * M_SQRT2 + 2;
constexpr double kKeeperSpeedMargin = 1.1;

// The ball's speed (mm/s) with its spin's kinetic energy added: a disc's I / m is r^2 / 2.
double BallSpeedBound(const b2Body& ball) {
  const double v = sim::ToMm(ball.GetLinearVelocity().Length());
  const double spin = ball.GetAngularVelocity() * sim::ball::kRadius;
  return std::sqrt(v * v + spin * spin / 2);
}

// How far (mm) a ball at `speed` can go in `seconds` under a velocity decay of `drag` per s.
double TravelBound(double speed, double drag, double seconds) {
  const double travel = drag > 0 ? speed * -std::expm1(-drag * seconds) / drag : speed * seconds;
  return travel + kTravelMarginMm;
}

// The straight-line distance (mm) from the ball's centre to where BallInGoal holds.
double DistanceToGoal(const b2Body& ball) {
  const b2Vec2 p = ball.GetPosition();
  const double dx = std::max(0.0, sim::ToMm(p.x) + sim::field::kHalfLength + sim::ball::kRadius);
  const double dy = std::max(0.0, std::fabs(sim::ToMm(p.y)) - sim::field::kGoalHalfMouth);
  return std::hypot(dx, dy);
}

}  // namespace

bool BallInGoal(const b2Body& ball) {
  const b2Vec2 p = ball.GetPosition();
  return BallInGoal({sim::ToMm(p.x), sim::ToMm(p.y)});
}

bool BallCannotScore(const sim::SoccerWorld& world, bool with_keeper, long steps) {
  const double seconds = steps * sim::kStepSeconds;
  const b2Body& ball = world.ball(0);
  const double travel = TravelBound(BallSpeedBound(ball), world.platform().ball_drag_per_s, seconds);
  if (travel >= DistanceToGoal(ball)) return false;
  if (!with_keeper) return true;
  const b2Body& robot = world.robot(0);
  const double speed = std::max(world.platform().top_speed_mm_s, sim::ToMm(robot.GetLinearVelocity().Length()));
  const double gap = sim::ToMm((ball.GetPosition() - robot.GetPosition()).Length()) - kKeeperReachMm - sim::ball::kRadius;
  return gap > kKeeperSpeedMargin * speed * seconds + travel;
}

ShotPlayer::ShotPlayer(sim::SoccerWorld& world, Controller* keeper, const pb::ShotDistribution& shots,
                       double front_band_mm, ShotTotals& totals, EpisodeRecorder* recorder)
    : world_(world), keeper_(keeper), limit_(std::lround(shots.time_limit_s() / sim::kStepSeconds)),
      strict_(shots.outcome_rule() == pb::ShotDistribution::STRICT),
      front_band_mm_(front_band_mm), totals_(totals), recorder_(recorder) {
  totals_.touched_then_scored_measured = strict_;
}

bool BallInGoal(const sim::Point& ball) {
  return ball.x < -sim::field::kHalfLength - sim::ball::kRadius && std::fabs(ball.y) < sim::field::kGoalHalfMouth;
}

void ShotPlayer::Step() {
  if (keeper_) keeper_->Control(step_, recorder_ ? recorder_->trace() : nullptr);
  ++step_;
  world_.Step();
  if (recorder_) recorder_->Frame(world_);
  ++totals_.iterations;
  if (!keeper_) return;
  const sim::RobotEnvironment& env = keeper_->env();
  totals_.intercept_distance_sum_mm += env.Read(var::kLeftGoalInterceptDistance, pb::TARGET_BALL);
  const double line_distance = env.Read(var::kRobotLeftGoalDistance, pb::TARGET_BALL);
  totals_.line_distance_sum_mm += line_distance;
  if (line_distance <= front_band_mm_) totals_.seconds_in_front += sim::kStepSeconds;
  totals_.north_angle_sum_deg += env.Read(var::kAbsRobotNorthAngle, pb::TARGET_BALL);
  if (sim::ToMm(world_.robot(0).GetPosition().x) < -sim::field::kHalfLength)
    totals_.seconds_in_goal += sim::kStepSeconds;
}

bool ShotPlayer::Settled(long steps_left) const {
  return early_stop_ && BallCannotScore(world_, keeper_ != nullptr, steps_left);
}

ShotOutcome ShotPlayer::Play(const Shot& shot) {
  sim::PlaceBall(world_.ball(0), shot.x, shot.y, shot.vx, shot.vy);
  world_.ClearTouches();
  ++totals_.shots;
  double closest = kMaxSavedDistance;
  bool touched = false;
  for (long i = 0; i < limit_; ++i) {
    Step();
    if (keeper_ && !touched) {
      const b2Vec2 d = world_.ball(0).GetPosition() - world_.robot(0).GetPosition();
      closest = std::min(closest, sim::ToMm(d.Length()));
      touched = world_.touched(0);
      if (touched && !strict_) break;
    }
    if (BallInGoal(world_.ball(0))) {
      ++totals_.goals;
      totals_.touched_then_scored += touched;
      return ShotOutcome::kGoal;
    }
    if (touched && Settled(limit_ - i - 1)) break;
  }
  if (!touched) {
    ++totals_.timeouts;
    return ShotOutcome::kTimeout;
  }
  ++totals_.saves;
  totals_.saved_distance_sum_mm += closest;
  return ShotOutcome::kSave;
}

void ShotPlayer::Hold(const Shot& shot, long steps, const std::function<void()>& after_step) {
  for (long i = 0; i < steps; ++i) {
    sim::PlaceBall(world_.ball(0), shot.x, shot.y, 0, 0);
    Step();
    after_step();
  }
}

}  // namespace cgnp
