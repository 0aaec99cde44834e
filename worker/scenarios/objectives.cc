#include "scenarios/objectives.h"

#include <algorithm>

namespace cgnp {

PursuitScore ScorePursuit(const std::vector<PursuitRobot>& robots) {
  constexpr double w1 = 1.8, w2 = 0.5, w3 = 0.8, w4 = 3.2, w5 = 0.8;
  PursuitScore s{};
  const double n = static_cast<double>(robots.size());
  double sum = 0;
  for (const PursuitRobot& r : robots) {
    const double weighted = w1 * r.collision_iteration + w2 * r.collision_angle +
                            w3 * r.angle_to_ball + w4 * r.angle_delta;
    sum += weighted;
    s.worst_robot = std::max(s.worst_robot, weighted);
    s.collision_iteration += r.collision_iteration / n;
    s.collision_angle += r.collision_angle / n;
    s.angle_to_ball += r.angle_to_ball / n;
    s.angle_delta += r.angle_delta / n;
  }
  s.fitness = 1.0 / (sum / n + w5 * s.worst_robot);
  return s;
}

RotationScore ScoreRotation(const std::vector<RotationRobot>& robots) {
  constexpr double w1 = 3.0, w2 = 1.0, w3 = 1.0;
  RotationScore s{};
  const double n = static_cast<double>(robots.size());
  for (const RotationRobot& r : robots) {
    s.angle_to_ball += r.angle_to_ball / n;
    s.final_penalty += r.final_angle / n;
    s.worst_robot = std::max(s.worst_robot, w1 * r.angle_to_ball + w2 * r.final_angle);
  }
  s.fitness = 1.0 / (w1 * s.angle_to_ball + w2 * s.final_penalty + w3 * s.worst_robot);
  return s;
}

double MeanOverSteps(double sum, long steps) { return steps > 0 ? sum / static_cast<double>(steps) : 0.0; }

double ScoreGoalDefending(const ShotTotals& t) {
  const double avg_iter = 20.0 * MeanOverSteps(t.intercept_distance_sum_mm, t.iterations);
  return 1000.0 / (40.0 * t.goals + 40.0 / 1000.0 * t.saved_distance_sum_mm + avg_iter);
}

double ScoreGoalKeeper(const ShotTotals& t, const KeeperPenalties& p) {
  const double avg_iter = MeanOverSteps(t.intercept_distance_sum_mm + 2.5 * t.line_distance_sum_mm +
                                   t.north_angle_sum_deg, t.iterations);
  return 1000.0 / (p.per_goal * t.goals + 40.0 / 1000.0 * t.saved_distance_sum_mm + 20.0 * avg_iter +
                   p.per_second_in_goal * t.seconds_in_goal + p.per_unrecovered * p.unrecovered);
}

}  // namespace cgnp
