#ifndef CGNP_WORKER_SCENARIOS_GOAL_KEEPER_H_
#define CGNP_WORKER_SCENARIOS_GOAL_KEEPER_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "proto/scenario.pb.h"
#include "scenarios/scenario_types.h"
#include "sim/robot.h"

namespace cgnp {

// The multi-behavioural keeper (thesis Section 7.4): never reset, displaced before some
// shots, scored by Eq. 7.4. Its metrics are the shot metrics (shot_scenarios.h) and these.
namespace keeper_metric {
inline constexpr char kDisplacements[] = "displacements";
inline constexpr char kRecoveries[] = "recoveries";   // displacements it got back from in time
inline constexpr char kTimeInFront[] = "time_in_front_s";
inline constexpr char kSecondsInGoal[] = "seconds_in_goal";
inline constexpr char kMeanLineDistance[] = "mean_line_distance_mm";
inline constexpr char kMeanNorthAngle[] = "mean_north_angle_deg";
}  // namespace keeper_metric

// Where the keeper starts for `seed`: anywhere in the left quarter, any heading.
sim::Pose KeeperStart(std::uint64_t seed);
// Where episode `episode` (goal_keeper.episode_shots) starts: episode 0 at KeeperStart, the
// others at starts of their own, drawn the same way.
sim::Pose KeeperEpisodeStart(std::uint64_t seed, int episode);

// Per shot, where the keeper is thrown before it for `seed`, or nothing: displacements
// come with the keeper's displacement_probability, each at least 300 mm off the keeper line
// at x = `line_x` (sim::sensing::KeeperLineX of the scenario's platform).
std::vector<std::optional<sim::Pose>> KeeperDisplacements(const pb::GoalKeeper& keeper, std::uint64_t seed,
                                                          double line_x);

// Whether a displaced keeper at `pose` is back in goal: within `distance` of the keeper line
// at x = `line_x` across the goal mouth, heading within `angle` of north. Against the mouth,
// not the reach of the line the platform's sensors use (keeper_line_half_length_mm may go
// beyond it), so that the objective stays the same whatever the sensors see.
bool KeeperBackInGoal(const sim::Pose& pose, double line_x, double distance, double angle);

const ScenarioType& GoalKeeperType();

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_GOAL_KEEPER_H_
