#include "scenarios/shot_blocks.h"

#include "scenarios/scenario_types.h"
#include "util/input_error.h"

namespace cgnp {
namespace {

const ScenarioType& TypeOf(const pb::Scenario& scenario) {
  const ScenarioType* type = FindScenarioType(scenario.kind_case());
  if (!type) throw InputError("the scenario names no scenario");
  return *type;
}

const ScenarioType& SliceableTypeOf(const pb::Scenario& scenario) {
  const ScenarioType& type = TypeOf(scenario);
  if (!type.run_block || !type.reduce_blocks) throw InputError(WhyNotSliceable(scenario));
  return type;
}

}  // namespace

bool HasIndependentRuns(const pb::Scenario& scenario) {
  const ScenarioType& type = TypeOf(scenario);
  return type.run_block && type.reduce_blocks;
}

std::string WhyNotSliceable(const pb::Scenario& scenario) {
  const ScenarioType& type = TypeOf(scenario);
  return type.name + " cannot be evaluated in slices: " + type.not_sliced;
}

int IndependentRunCount(const pb::Scenario& scenario) { return SliceableTypeOf(scenario).size(scenario).count; }

std::vector<double> EvaluateBlock(const Network* network, const pb::Scenario& scenario, std::uint64_t seed,
                                  const ShotBlock& block) {
  return SliceableTypeOf(scenario).run_block(network, scenario, seed, block);
}

Evaluation ReduceBlocks(const pb::Scenario& scenario, const std::vector<double>& records) {
  return SliceableTypeOf(scenario).reduce_blocks(scenario, records);
}

}  // namespace cgnp
