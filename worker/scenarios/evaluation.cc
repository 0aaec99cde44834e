#include "scenarios/evaluation.h"

#include "scenarios/scenario_runs.h"
#include "util/input_error.h"

namespace cgnp {

Evaluation Evaluate(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                    EpisodeRecorder* recorder) {
  switch (scenario.kind_case()) {
    case pb::Scenario::kTargetPursuit: return RunTargetPursuit(network, scenario, seed, recorder);
    case pb::Scenario::kTargetRotation: return RunTargetRotation(network, scenario, seed, recorder);
    case pb::Scenario::kGoalDefending: return RunGoalDefending(network, scenario, seed, recorder);
    case pb::Scenario::kGoalKeeper: return RunGoalKeeper(network, scenario, seed, recorder);
    case pb::Scenario::KIND_NOT_SET: break;
  }
  throw InputError("the scenario names no scenario");
}

nlohmann::json EvaluationToJson(const Evaluation& evaluation) {
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [name, value] : evaluation.metrics) metrics[name] = value;
  return {{"fitness", evaluation.fitness}, {"metrics", metrics}};
}

}  // namespace cgnp
