#ifndef CGNP_COORDINATOR_CONFIRMATION_SHOTS_H_
#define CGNP_COORDINATOR_CONFIRMATION_SHOTS_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "cgnp/genome.h"
#include "in_process_evaluator.h"
#include "proto/training.pb.h"

namespace cgnp {

// The shots that confirm hill climbing's moves (pb::Confirmation): a genome's fitness is its
// mean over the confirmation seeds, each seed's shots drawn as the training scenario draws
// them (with `shots` shots when set). Evaluated in this process, on `threads` threads, the
// worker's own code (InProcessEvaluator), so that the figures depend on nothing but the
// genome and the settings: not on which workers train, nor on their number. It keeps
// nothing: the trainer keeps the figures (SearchState::confirmed, in checkpoints).
class ConfirmationShots {
 public:
  // `training`: the run's definition; `confirmation`: resolved, with at least one seed.
  ConfirmationShots(const pb::RunDefinition& training, const pb::Confirmation& confirmation, int threads,
                    const std::atomic<bool>* interrupted);

  // Mean fitness over the seeds of each genome, in order (seeds summed in their order, so the
  // bits are fixed). Throws RunFailure when an evaluation fails.
  std::vector<double> Fitness(const std::vector<Genome>& genomes);

  int seeds() const { return static_cast<int>(seeds_.size()); }

 private:
  std::vector<std::unique_ptr<InProcessEvaluator>> seeds_;   // one per seed
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_CONFIRMATION_SHOTS_H_
