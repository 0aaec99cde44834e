#ifndef CGNP_COORDINATOR_DASHBOARD_REPLAY_H_
#define CGNP_COORDINATOR_DASHBOARD_REPLAY_H_

#include <cstdint>

#include <nlohmann/json.hpp>

#include "cgnp/network.h"
#include "proto/scenario.pb.h"

namespace cgnp {

// One shot (goal_defending, goal_keeper) or one pursuit run (target_pursuit) of a network
// in a resolved scenario, step by step, computed by the evaluation the workers run
// (Evaluate, scenarios/evaluation.h) and nothing else: a pure function of the network, the
// scenario, the seed and the index.
//   - Shot k of a shot scenario is played as the scenario's first k + 1 shots (the n-th shot
//     depends only on the seed and n; the keeper plays on from shot to shot, so what came
//     before shapes it); its frames are those after the first k shots' (their `iterations`),
//     a displacement's wait before it included; its outcome is the count the (k + 1)-th
//     shot added: "save", "goal" or "timeout".
//   - Run k of a pursuit is the scenario's k-th run (between its k-th and k + 1-th cut);
//     "reached" when the robot touched its ball, else "missed".
// At most kMaxReplayFrames frames are kept ("truncated" then says so).
//
// The answer: {scenario (its kind), unit ("shots", "runs"), index, count (shots or runs in
// the scenario), seed, outcome, truncated, step_s, field: {half_length, half_width,
// goal_half_mouth, goal_depth, keeper_line_x, keeper_line_half_length, robot_half_size,
// ball_radius} (mm), frames: [{r: [x, y, heading_deg], w: [left, right], b: [x, y], x:
// whether the network executed, n: the node that acted (NetworkGraph's path; the latest
// one's when it did not execute), ran: the paths it ran}], evaluation: the evaluation the
// replay was cut from ({fitness, metrics}: k + 1 shots, or the whole pursuit)}.
// Throws InputError for an index outside the scenario or a scenario without shots or runs.
inline constexpr int kMaxReplayFrames = 7200;   // two minutes of the platform's 60 Hz

nlohmann::json Replay(const Network& network, const pb::Scenario& scenario, std::uint64_t seed, int index);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_REPLAY_H_
