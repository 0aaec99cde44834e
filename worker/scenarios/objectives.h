#ifndef CGNP_WORKER_SCENARIOS_OBJECTIVES_H_
#define CGNP_WORKER_SCENARIOS_OBJECTIVES_H_

#include <vector>

namespace cgnp {

// The thesis's objective functions (Equations 7.1-7.4), as pure functions of what a
// scenario measured, with the resolutions of docs/PLATFORM.md where the thesis is
// vague. Each returns the fitness (to maximise) and its denominator's components.

// Eq. 7.1, per robot: the four components already scaled to [0, 1]: the step of first
// contact / the time limit in steps, |angle at contact| / 180, mean |angle to ball| / 180
// and mean angle increase / the largest turn possible in one step.
struct PursuitRobot {
  double collision_iteration, collision_angle, angle_to_ball, angle_delta;
};
struct PursuitScore {
  double fitness;
  double collision_iteration, collision_angle, angle_to_ball, angle_delta;  // means over robots
  double worst_robot;   // the largest per-robot weighted sum, in [0, 6.3]
};
// Weights w1..w5 = 1.8, 0.5, 0.8, 3.2, 0.8. Every summed term is averaged over robots, so the
// worst possible fitness is 1 / (6.3 + 0.8 x 6.3) = 1 / 11.34.
PursuitScore ScorePursuit(const std::vector<PursuitRobot>& robots);

// Eq. 7.2, per robot: mean |angle to ball| / 180 and final |angle| / 180.
struct RotationRobot {
  double angle_to_ball, final_angle;
};
struct RotationScore {
  double fitness;
  double angle_to_ball, final_penalty;   // means over robots
  double worst_robot;                    // the largest per-robot 3 x angle + final, in [0, 4]
};
// w1 = 3, w2 = w3 = 1; the worst possible fitness is 1 / 8.
RotationScore ScoreRotation(const std::vector<RotationRobot>& robots);

// Eq. 7.3 and 7.4: what a run of shots measured.
struct ShotTotals {
  int shots = 0, saves = 0, goals = 0, timeouts = 0;
  int touched_then_scored = 0;        // touched shots that ended (or would have ended) in the goal
  bool touched_then_scored_measured = false;   // whether play after a touch was followed (not scored)
  double saved_distance_sum_mm = 0;   // sum over saves of the closest robot-ball distance (capped at 1000)
  long iterations = 0;                // simulation steps over all shots
  double intercept_distance_sum_mm = 0;   // per step: robot to the interception point
  double line_distance_sum_mm = 0;        // per step: robot to the keeper line
  double north_angle_sum_deg = 0;         // per step: |angle to north|
  double seconds_in_goal = 0;
  double seconds_in_front = 0;            // within the front band of the keeper line (not scored)
};
// The mean per step of a sum over `steps` steps (0 for none).
double MeanOverSteps(double sum, long steps);

// Eq. 7.3: 1000 / (40 goals + 40/1000 x sum of distances in saves + AvgIter), AvgIter the
// mean over steps of 20 x the distance to the interception point.
double ScoreGoalDefending(const ShotTotals& totals);
// What the keeper scenario adds to Eq. 7.4 beyond the thesis (both 0 there).
struct KeeperPenalties {
  double per_goal = 40;              // goal_keeper.goal_penalty (the thesis's 40 when unset)
  double per_second_in_goal = 0;     // goal_keeper.goal_entry_penalty
  double per_unrecovered = 0;        // goal_keeper.unrecovered_penalty
  int unrecovered = 0;               // displacements not recovered before the ball's release
};

// Eq. 7.4: 1000 / (per_goal x goals (the thesis: 40) + 40/1000 x sum of distances in saves + 20 AvgIter
// + per_second_in_goal x seconds in the goal + per_unrecovered x unrecovered), AvgIter the
// mean over steps of (distance to the interception point + 2.5 x distance to the keeper
// line + |angle to north|).
double ScoreGoalKeeper(const ShotTotals& totals, const KeeperPenalties& penalties = {});

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_OBJECTIVES_H_
