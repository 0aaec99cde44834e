#include "confirmation_shots.h"


#include "scenarios/scenario_types.h"

namespace cgnp {
namespace {

pb::RunDefinition OnSeed(const pb::RunDefinition& training, std::uint64_t seed, int shots) {
  pb::RunDefinition d = training;
  d.set_evaluation_seed(seed);
  if (shots > 0) {
    const ScenarioType* type = FindScenarioType(d.scenario().kind_case());
    if (type && type->set_shots) type->set_shots(*d.mutable_scenario(), shots);
  }
  return d;
}

}  // namespace

ConfirmationShots::ConfirmationShots(const pb::RunDefinition& training, const pb::Confirmation& confirmation,
                                     int threads, const std::atomic<bool>* interrupted) {
  for (const std::uint64_t seed : confirmation.seeds())
    seeds_.push_back(std::make_unique<InProcessEvaluator>(OnSeed(training, seed, confirmation.shots()), threads,
                                                          /*max_failures=*/1, interrupted));
}

std::vector<double> ConfirmationShots::Fitness(const std::vector<Genome>& genomes) {
  std::vector<EvaluationTask> tasks;
  for (size_t i = 0; i < genomes.size(); ++i) tasks.push_back(EvaluationTask{i + 1, genomes[i]});
  std::vector<double> sum(genomes.size(), 0.0);
  for (const auto& seed : seeds_) {
    const std::vector<TaskResult> results = seed->EvaluateAll(tasks);
    for (size_t i = 0; i < results.size(); ++i) sum[i] += results[i].fitness;
  }
  for (double& s : sum) s /= static_cast<double>(seeds_.size());
  return sum;
}

}  // namespace cgnp
