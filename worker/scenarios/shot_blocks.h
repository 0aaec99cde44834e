#ifndef CGNP_WORKER_SCENARIOS_SHOT_BLOCKS_H_
#define CGNP_WORKER_SCENARIOS_SHOT_BLOCKS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "cgnp/network.h"
#include "proto/scenario.pb.h"
#include "scenarios/evaluation.h"
#include "task/shot_block.h"

namespace cgnp {

// Evaluations in slices (task/shot_block.h). A scenario can be sliced when its runs are
// independent: each run plays in a world of its own with the network reset, and its
// objective is computed from per-run records, so runs [begin, end) evaluated alone measure
// what they measure inside the whole evaluation. Target pursuit (a run per start, heading
// and ball) and goal defending (a run per shot) can; the others cannot:
//   - target rotation plays every robot in one shared world;
//   - the keeper is never reset between shots.

// Whether `scenario` (resolved) can be sliced.
bool HasIndependentRuns(const pb::Scenario& scenario);

// Why it cannot, for config errors: "goal_keeper: the keeper is never reset ...".
std::string WhyNotSliceable(const pb::Scenario& scenario);

// Its number of runs (what slices cut).
int IndependentRunCount(const pb::Scenario& scenario);

// The records of runs `block` of the evaluation of `network` (a template, copied) in the
// scenario with `seed`: a fixed number of doubles per run, in run order. Throws InputError
// for a scenario that cannot be sliced or a block outside its runs.
std::vector<double> EvaluateBlock(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                                  const ShotBlock& block);

// The evaluation the whole scenario gives, from every run's records in run order (the
// blocks' records concatenated): bit-identical to Evaluate. Throws InputError when the
// records are not those of every run.
Evaluation ReduceBlocks(const pb::Scenario& scenario, const std::vector<double>& records);

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_SHOT_BLOCKS_H_
