#ifndef CGNP_WORKER_SCENARIOS_RUN_EVALUATOR_H_
#define CGNP_WORKER_SCENARIOS_RUN_EVALUATOR_H_

#include <memory>
#include <optional>
#include <string>

#include "cgnp/genome.h"
#include "cgnp/network.h"
#include "proto/training.pb.h"
#include "task/shot_block.h"
#include "task/task_result.h"

namespace cgnp {

// Evaluates genomes of one run: decodes each against the run's template and evaluates it in
// the run's scenario with the run's evaluation seed. Evaluate is const and thread-safe: any
// number of threads may evaluate at once, and results never depend on which or in what order.
class RunEvaluator {
 public:
  // Throws InputError when the definition's network or scenario does not build.
  explicit RunEvaluator(const pb::RunDefinition& definition);

  // The whole evaluation; with a block, the records of that block's runs alone
  // (scenarios/shot_blocks.h: an error result for a scenario that cannot be sliced).
  TaskResult Evaluate(const Genome& genome, const std::optional<ShotBlock>& block = std::nullopt) const;

  int genome_length() const { return genome_length_; }
  const Network& network_template() const { return *template_; }

 private:
  pb::RunDefinition definition_;
  std::unique_ptr<Network> template_;
  int genome_length_;
};

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_RUN_EVALUATOR_H_
