#ifndef CGNP_WORKER_SCENARIOS_EVALUATION_H_
#define CGNP_WORKER_SCENARIOS_EVALUATION_H_

#include <cstdint>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "cgnp/network.h"
#include "cgnp/trace.h"
#include "proto/scenario.pb.h"
#include "sim/world.h"

namespace cgnp {

// What one evaluation measured: the scenario's fitness (to maximise) and every component
// and count behind it, by name (each scenario's names are constants in its header).
struct Evaluation {
  double fitness = 0;
  std::map<std::string, double> metrics;

  // The metric `name`, or 0 when the scenario does not measure it.
  double Metric(const std::string& name) const {
    const auto it = metrics.find(name);
    return it == metrics.end() ? 0.0 : it->second;
  }
};

// The fitness's key beside the metrics in JSON (EvaluationToJson, heldout.json).
inline constexpr char kFitness[] = "fitness";

// Sees every step of an evaluation (for pictures and replays); Cut marks a break in the
// trails, such as a reset between shots. `trace` is where the network of robot 0 (the
// keeper, the pursuer) writes its execution steps (cgnp/trace.h), or null for none: the
// steps of one control step come before that step's Frame. It only observes: results are
// the same with and without it.
class EpisodeRecorder {
 public:
  virtual ~EpisodeRecorder() = default;
  virtual void Frame(const sim::SoccerWorld& world) = 0;
  virtual void Cut() {}
  virtual TraceSink* trace() { return nullptr; }
};

// The seed `eval` uses when none is given: the pursuit scenario's grid without jitter, and
// the same shots every time.
inline constexpr std::uint64_t kDefaultSeed = 0;

// Evaluates `network` (a template: it is copied, never changed) in the resolved scenario
// (ResolveScenario), by its type's run (scenario_types.h). A pure function: the same inputs give bit-identical results in any
// process, thread or order. A null network runs the scenario without a robot (goal
// scenarios only: every shot should then be a goal).
Evaluation Evaluate(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                    EpisodeRecorder* recorder = nullptr);

// {"fitness": ..., "metrics": {...}}.
nlohmann::json EvaluationToJson(const Evaluation& evaluation);

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_EVALUATION_H_
