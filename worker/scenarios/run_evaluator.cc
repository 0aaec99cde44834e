#include "scenarios/run_evaluator.h"

#include <chrono>
#include <cmath>

#include "cgnp/network_io.h"
#include "scenarios/evaluation.h"
#include "scenarios/scenario_config.h"
#include "scenarios/shot_blocks.h"
#include "util/input_error.h"

namespace cgnp {

RunEvaluator::RunEvaluator(const pb::RunDefinition& definition)
    : definition_(definition),
      template_(BuildNetwork(definition.network(), BuildContext{"run " + definition.run_id(), "", "", 0})),
      genome_length_(static_cast<int>(ListGenes(*template_).size())) {
  // Re-resolving checks the ranges of a scenario that came over the wire.
  definition_.set_allocated_scenario(new pb::Scenario(ResolveScenario(definition.scenario(), "run " + definition.run_id())));
}

TaskResult RunEvaluator::Evaluate(const Genome& genome, const std::optional<ShotBlock>& block) const {
  const auto start = std::chrono::steady_clock::now();
  TaskResult result;
  try {
    const std::unique_ptr<Network> network = Decode(*template_, genome);
    if (block) {
      result.block_records = EvaluateBlock(network.get(), definition_.scenario(), definition_.evaluation_seed(), *block);
      for (double v : result.block_records)
        if (!std::isfinite(v)) throw InputError("a run's record is not a finite number");
      result.ok = true;
      result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return result;
    }
    const Evaluation evaluation = cgnp::Evaluate(network.get(), definition_.scenario(), definition_.evaluation_seed());
    if (!std::isfinite(evaluation.fitness)) {
      result.error = "the fitness is not a finite number";
    } else {
      result.ok = true;
      result.fitness = evaluation.fitness;
      result.metrics = evaluation.metrics;
    }
  } catch (const std::exception& e) {
    result.error = e.what();
    result.block_records.clear();
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace cgnp
