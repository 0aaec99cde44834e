#ifndef CGNP_WORKER_SCENARIOS_EVALUATION_H_
#define CGNP_WORKER_SCENARIOS_EVALUATION_H_

#include <cstdint>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "cgnp/network.h"
#include "proto/scenario.pb.h"
#include "sim/world.h"

namespace cgnp {

// What one evaluation measured: the scenario's fitness (to maximise) and every component
// and count behind it, by name.
struct Evaluation {
  double fitness = 0;
  std::map<std::string, double> metrics;
};

// Sees every step of an evaluation (for pictures); Cut marks a break in the trails, such as
// a reset between shots.
class EpisodeRecorder {
 public:
  virtual ~EpisodeRecorder() = default;
  virtual void Frame(const sim::SoccerWorld& world) = 0;
  virtual void Cut() {}
};

// The seed `eval` uses when none is given: the pursuit scenario's grid without jitter, and
// the same shots every time.
inline constexpr std::uint64_t kDefaultSeed = 0;

// Evaluates `network` (a template: it is copied, never changed) in the resolved scenario
// (ResolveScenario). A pure function: the same inputs give bit-identical results in any
// process, thread or order. A null network runs the scenario without a robot (goal
// scenarios only: every shot should then be a goal).
Evaluation Evaluate(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                    EpisodeRecorder* recorder = nullptr);

// {"fitness": ..., "metrics": {...}}.
nlohmann::json EvaluationToJson(const Evaluation& evaluation);

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_EVALUATION_H_
