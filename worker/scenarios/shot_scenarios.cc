#include "scenarios/shot_scenarios.h"

#include <algorithm>

#include "util/number_text.h"

namespace cgnp {
std::map<std::string, double> ShotMetrics(const ShotTotals& t) {
  using namespace shot_metric;
  std::map<std::string, double> metrics{{kShots, static_cast<double>(t.shots)},
          {kSaves, static_cast<double>(t.saves)},
          {kGoals, static_cast<double>(t.goals)},
          {kTimeouts, static_cast<double>(t.timeouts)},
          {kSaveRate, t.shots > 0 ? static_cast<double>(t.saves) / t.shots : 0.0},
          {kMeanInterceptDistance, MeanOverSteps(t.intercept_distance_sum_mm, t.iterations)},
          {kIterations, static_cast<double>(t.iterations)}};
  if (t.touched_then_scored_measured) metrics[kTouchedThenScored] = t.touched_then_scored;
  return metrics;
}

void ResolveShots(pb::ShotDistribution& s, const std::string& prefix, const Resolver& r) {
  using S = pb::ShotDistribution;
  r.Resolve(s, &S::min_distance_mm, &S::set_min_distance_mm, prefix + "shot.min_distance_mm", 400.0, 100.0, 2100.0);
  r.Resolve(s, &S::max_distance_mm, &S::set_max_distance_mm, prefix + "shot.max_distance_mm", 1500.0, s.min_distance_mm(), 2100.0);
  r.Resolve(s, &S::side_margin_mm, &S::set_side_margin_mm, prefix + "shot.side_margin_mm", 100.0, 30.0, 800.0);
  r.Resolve(s, &S::min_speed_mm_s, &S::set_min_speed_mm_s, prefix + "shot.min_speed_mm_s", 600.0, 50.0, 10000.0);
  r.Resolve(s, &S::max_speed_mm_s, &S::set_max_speed_mm_s, prefix + "shot.max_speed_mm_s", 1600.0, s.min_speed_mm_s(), 10000.0);
  r.Resolve(s, &S::time_limit_s, &S::set_time_limit_s, prefix + "shot.time_limit_s", 6.0, 0.1, 60.0);
}

std::string DescribeShots(const pb::ShotDistribution& s) {
  return "shot from " + Fixed(s.min_distance_mm(), 0) + "\u2013" + Fixed(s.max_distance_mm(), 0) +
         " mm off the left wall at " + Fixed(s.min_speed_mm_s(), 0) + "\u2013" + Fixed(s.max_speed_mm_s(), 0) +
         " mm/s, " + Significant(s.time_limit_s()) + " s each" +
         (s.outcome_rule() == pb::ShotDistribution::STRICT ? ", strict outcomes" : "");
}

std::string ShotResults(const Evaluation& e) {
  using namespace shot_metric;
  return ", save_rate " + Fixed(e.Metric(kSaveRate), 3) + " (" + Fixed(e.Metric(kSaves), 0) + " saves, " +
         Fixed(e.Metric(kGoals), 0) + " goals, " + Fixed(e.Metric(kTimeouts), 0) + " time-outs)";
}

int DrawnShotCount(int shots, bool all) { return all ? shots : std::min(shots, kDrawnShots); }

std::string DrawnShots(int shown, int shots) {
  if (shown == shots) return shots == 1 ? "the one shot" : "all " + std::to_string(shots) + " shots";
  return "the first " + std::to_string(shown) + " of " + std::to_string(shots) + " shots";
}

std::vector<std::string> ShotHeldoutMetrics() {
  using namespace shot_metric;
  return {kShots, kSaves, kGoals, kTimeouts, kSaveRate, kTouchedThenScored};   // the last under STRICT only
}

std::vector<ReportColumn> ShotHeldoutColumns() {
  using namespace shot_metric;
  using Shown = ReportColumn::Shown;
  return {{"save rate", kSaveRate, Shown::kPercent, 1},
          {"saves", kSaves, Shown::kFixed, 0},
          {"goals", kGoals, Shown::kFixed, 0},
          {"time-outs", kTimeouts, Shown::kFixed, 0}};
}

}  // namespace cgnp
