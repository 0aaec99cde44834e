#ifndef CGNP_WORKER_SCENARIOS_SHOT_PLAYER_H_
#define CGNP_WORKER_SCENARIOS_SHOT_PLAYER_H_

#include <functional>

#include "scenarios/controller.h"
#include "scenarios/evaluation.h"
#include "scenarios/objectives.h"
#include "scenarios/shots.h"

namespace cgnp {

enum class ShotOutcome { kSave, kGoal, kTimeout };

// Whether a ball at `ball` (mm) is a goal: the whole ball past the left goal line, inside
// the goal.
bool BallInGoal(const sim::Point& ball);
bool BallInGoal(const b2Body& ball);

// Whether the ball can no longer end in the goal within `steps` more steps, whatever the
// keeper (robot 0, if any) does. Conservative, from two bounds that hold along any path,
// bounces included: (1) the ball's travel: drag multiplies its velocity by
// exp(-ball_drag_per_s / 60) every step and a bounce (restitution 0.9, friction) never adds
// energy, so it travels at most v (1 - exp(-k T)) / k in T seconds, v its speed with its
// spin's energy added (spin can turn into speed at a bounce); no path into the goal is
// shorter than the straight line, so a ball whose travel falls short of the goal cannot
// score by itself. (2) The keeper: its centre moves at most max(top speed, its speed) per
// second, so if it cannot close the gap to the ball before the time is up (the ball's travel
// included) it cannot push the ball in. Both carry margins for Box2D's position correction.
// With the default drag of 0.25/s (2) decides: the stop comes only late in a shot.
bool BallCannotScore(const sim::SoccerWorld& world, bool with_keeper, long steps);

// Plays shots at the left goal in a world with one ball (index 0) and at most one keeper
// (robot 0, driven by `keeper`, or none when it is null), and adds what it measures to
// `totals` every step: the distance to the interception point, to the keeper line, the
// angle to north, time inside the goal and within `front_band_mm` of the keeper line, and
// the outcome of every shot. A shot ends as a goal once the whole ball is past the goal
// line inside the goal, and otherwise as a time-out at the shot's time limit (no save);
// a shot the keeper touches ends by the distribution's outcome rule:
//  - THESIS (Section 7.3.1): a save at the first touch; touched_then_scored is not measured.
//    Following the ball unseen after the save would be needed, and it changes the world the
//    next shot starts from in the keeper scenario, which is never reset (Goal Defending plays
//    every shot in a world of its own), so it is not done.
//  - STRICT: play goes on and is scored; a goal before the time limit is a goal, anything
//    else a save (at the first touch's closest distance). The shot stops early once
//    BallCannotScore: the outcome is then settled.
// touched_then_scored (STRICT only) counts the touched shots that end in the goal; in Goal
// Defending they are the THESIS saves that would have ended in the goal had play gone on.
class ShotPlayer {
 public:
  ShotPlayer(sim::SoccerWorld& world, Controller* keeper, const pb::ShotDistribution& shots,
             double front_band_mm, ShotTotals& totals, EpisodeRecorder* recorder);

  ShotOutcome Play(const Shot& shot);

  // Keeps the ball still at the shot's start for `steps` steps while the keeper plays on;
  // `after_step` runs after each.
  void Hold(const Shot& shot, long steps, const std::function<void()>& after_step);

  // For tests: without the early stop every touched shot runs to its time limit.
  void set_early_stop(bool early_stop) { early_stop_ = early_stop; }

 private:
  void Step();
  bool Settled(long steps_left) const;

  sim::SoccerWorld& world_;
  Controller* keeper_;
  long limit_;
  bool strict_;
  bool early_stop_ = true;
  double front_band_mm_;
  ShotTotals& totals_;
  EpisodeRecorder* recorder_;
  long step_ = 0;                 // steps since the keeper's network started
};

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_SHOT_PLAYER_H_
