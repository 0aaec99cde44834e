#ifndef CGNP_WORKER_SCENARIOS_GOAL_DEFENDING_H_
#define CGNP_WORKER_SCENARIOS_GOAL_DEFENDING_H_

#include <cstdint>
#include <vector>

#include "proto/scenario.pb.h"
#include "scenarios/scenario_types.h"
#include "sim/platform.h"
#include "sim/robot.h"

namespace cgnp {

// Goal Defending (thesis Section 7.3): the keeper is reset before every shot, scored by
// Eq. 7.3. Its metrics are the shot metrics (shot_scenarios.h) and this one.
namespace defending_metric {
inline constexpr char kSavedDistanceSum[] = "saved_distance_sum_mm";   // Eq. 7.3's sum over saves
}  // namespace defending_metric

// Where the keeper starts every shot: on the platform's keeper line, mid-goal, facing north.
sim::Pose DefendingKeeperStart(const sim::PlatformSettings& platform);

// Where it starts each of a resolved scenario's shots: that start, moved by up to the
// scenario's start_spread (all the same without one).
std::vector<sim::Pose> DefendingKeeperStarts(const pb::Scenario& scenario, std::uint64_t seed);

const ScenarioType& GoalDefendingType();

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_GOAL_DEFENDING_H_
