#ifndef CGNP_COORDINATOR_RUN_STATE_H_
#define CGNP_COORDINATOR_RUN_STATE_H_

#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "individual.h"
#include "optimizer/optimizer.h"
#include "proto/training.pb.h"
#include "result_cache.h"
#include "run_outputs/generations_csv.h"
#include "training_config.h"
#include "util/random.h"

namespace cgnp {

// Where the search is: everything a replay (Trainer) starts over, so that it is one
// assignment of a fresh SearchState. A field added here is reset by replays and must be
// added to RunState::ToCheckpoint and FromCheckpoint (the resume tests catch a miss).
struct SearchState {
  // Before the first generation: the GA's random stream of the plan's seed, a fresh
  // optimizer of `genes`, an empty cache.
  SearchState(const TrainingPlan& plan, const std::vector<GeneInfo>& genes);

  std::unique_ptr<Optimizer> optimizer;   // GaSettings.optimizer; its SaveState in the checkpoint
  Random random;
  ResultCache cache;                      // every result the search used
  int generation = -1;                    // GA generations done; -1: none evaluated yet
  std::vector<Individual> population;
  int hc_round = 0;                       // hill-climbing rounds done
  std::vector<Individual> climbers;
  bool hc_local_max = false;
  std::uint64_t evaluations = 0;          // distinct evaluations asked for
  // Of those, the hill-climbing rounds' per climber (climbers' order): a neighbour shared by
  // several climbers counts for the first that asked for it. Empty before the first round.
  std::vector<std::uint64_t> climber_evaluations;
  // The rounds in which each climber moved (climbers' order). Empty before the first round.
  std::vector<int> climber_moves;
  // Hill climbing's confirmation figures (pb::Confirmation; ConfirmationShots::Fitness) of
  // every genome a move was confirmed against or with. Empty without confirmation.
  ResultCache confirmed;
  double ga_best = 0;                     // the final population's best, once the GA is done
  std::vector<GenerationRow> rows;        // generations.csv so far
};

// The run's whole state, all of it in checkpoint.pb: the search, and what survives a
// replay (task ids stay unique over the run, the time and the quarantine stand).
struct RunState {
  RunState(const TrainingPlan& plan, const std::vector<GeneInfo>& genes) : search(plan, genes) {}

  SearchState search;
  std::uint64_t next_task_id = 1;
  double seconds_before = 0;              // training time of the runs this one resumes
  std::set<std::string> quarantined;      // workers whose results were evaluated again

  // The checkpoint of this state for the run of `config_hash`, `training_seconds` into it.
  pb::Checkpoint ToCheckpoint(const std::string& config_hash, double training_seconds) const;

  // The state `checkpoint` holds, for the plan it was checked to belong to (ReadCheckpoint).
  // Checkpoints of earlier versions decode: without training_seconds, the time is the sum of
  // the rows' seconds. Throws InputError naming `where` for a damaged one.
  static RunState FromCheckpoint(const pb::Checkpoint& checkpoint, const TrainingPlan& plan,
                                 const std::vector<GeneInfo>& genes, const std::string& where);
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_RUN_STATE_H_
