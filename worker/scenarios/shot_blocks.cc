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
  const ScenarioType& type = SliceableTypeOf(scenario);
  const ScenarioSize size = type.size(scenario);
  if (block.begin < 0 || block.end > size.count || block.begin >= block.end)
    throw InputError(type.name + ": " + size.unit + " " + std::to_string(block.begin) + ".." +
                     std::to_string(block.end) + " are not a block of its " + std::to_string(size.count) + " " +
                     size.unit);
  return type.run_block(network, scenario, seed, block);
}

Evaluation ReduceBlocks(const pb::Scenario& scenario, const std::vector<double>& records) {
  return SliceableTypeOf(scenario).reduce_blocks(scenario, records);
}

}  // namespace cgnp
