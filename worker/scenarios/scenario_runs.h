#ifndef CGNP_WORKER_SCENARIOS_SCENARIO_RUNS_H_
#define CGNP_WORKER_SCENARIOS_SCENARIO_RUNS_H_

#include "scenarios/evaluation.h"

namespace cgnp {

// The four scenarios (thesis Sections 7.1-7.4), each in its own file; Evaluate dispatches.
Evaluation RunTargetPursuit(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                            EpisodeRecorder* recorder);
Evaluation RunTargetRotation(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                             EpisodeRecorder* recorder);
Evaluation RunGoalDefending(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                            EpisodeRecorder* recorder);
Evaluation RunGoalKeeper(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                         EpisodeRecorder* recorder);

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_SCENARIO_RUNS_H_
