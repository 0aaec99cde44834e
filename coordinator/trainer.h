#ifndef CGNP_COORDINATOR_TRAINER_H_
#define CGNP_COORDINATOR_TRAINER_H_

#include <chrono>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "cgnp/effective_genome.h"
#include "confirmation_shots.h"
#include "evaluator.h"
#include "individual.h"
#include "progress_sink.h"
#include "result_cache.h"
#include "run_outputs/summary.h"
#include "run_state.h"
#include "training_config.h"

namespace cgnp {

struct TrainingOutcome {
  double best_fitness = 0;
  double ga_best_fitness = 0;
  double hc_best_fitness = 0;
  bool hc_local_max_reached = false;
  std::uint64_t evaluations = 0;
};

// Runs one training: the GA for G generations, then hill climbing on the top share of the
// final population, evaluating through `evaluator` and writing into `out_dir` (the files'
// formats are run_outputs/'s):
//   checkpoint.pb      the RunState after every generation and round;
//   generations.csv    a row per GA generation, then per hill-climbing round;
//   best.textproto     the best network, self-contained;
//   summary.json       the run, its config and its results (RunSummary).
// Everything but the timings depends only on the plan: results are placed by task, never by
// arrival, and every random draw comes from the plan's seed; resuming from a checkpoint ends
// bit-identical to a run never interrupted.
//
// When the evaluator quarantines a worker (ResultVerifier), every cached result of that
// worker is evaluated again elsewhere; if any was wrong, the run starts over from its first
// generation with every correct result kept (so it costs nothing until the first
// generation that used a wrong one) and ends as if that worker had never taken part.
class Trainer {
 public:
  Trainer(const TrainingPlan& plan, Evaluator& evaluator, std::string out_dir, ProgressSink* progress);

  // Starts afresh, or continues from out_dir's checkpoint (which must belong to this plan).
  TrainingOutcome Run(bool resume);

  // Writes summary.json for a run that did not finish (status "failed" or "interrupted").
  void WriteFailure(const std::string& status, const std::string& message);

 private:
  std::vector<double> EvaluateGenomes(const std::vector<Genome>& genomes);
  std::vector<Individual> Evaluated(const std::vector<Genome>& genomes);
  void StartGa();
  void RunGa();
  void RunHillClimbing();
  // Whether `to` is better than `from` on the confirmation shots (hill_climbing.confirmation),
  // each evaluated there once over the run (SearchState::confirmed).
  bool Confirms(const Genome& from, const Genome& to);
  // Adds the evaluations one round's `neighbours` (per climber) will cost to each climber's count.
  void CountClimberEvaluations(const std::vector<std::vector<Genome>>& neighbours);
  // Adds a move to each climber that is better now than `before` this round.
  void CountClimberMoves(const std::vector<Individual>& before);
  // Each climber's account for summary.json (run_outputs/climber_summary.h).
  std::vector<ClimberSummary> ClimberAccounts() const;
  void AddRow(int generation, const std::vector<Individual>& individuals, double seconds);
  void Report(const std::string& phase, int generation, const std::vector<Individual>& individuals);
  void SaveCheckpoint();
  // Wall time spent training this config: this run's, plus that of the runs it resumes.
  double TrainingSeconds() const;
  void LoadCheckpoint();
  void WriteOutputs(const TrainingOutcome& outcome);
  // summary.json's fields every run has: the run, its config, its counts and timings.
  RunSummary SummaryOfRun(const std::string& status) const;
  // Evaluates again the results of workers quarantined since the last call; throws
  // ReplayNeeded when one of them was wrong.
  void RedoQuarantinedResults();
  // Back to before the first generation, keeping every result (now all correct) in store_;
  // what survives a replay is RunState's beyond its SearchState.
  void StartReplay(const std::string& why);
  Individual Best() const;
  static const Individual& BestOf(const std::vector<Individual>& individuals);
  // Writes the network of `genome` to out_dir/file, self-contained (run_outputs/network_files.h).
  void WriteNetwork(const std::string& file, const Genome& genome) const;

  SearchState& search() { return state_.search; }
  const SearchState& search() const { return state_.search; }

  TrainingPlan plan_;
  Evaluator& evaluator_;
  std::string out_dir_;
  ProgressSink* progress_;
  std::unique_ptr<Network> template_;
  std::vector<GeneInfo> genes_;
  EffectiveGenome effective_;         // the cache's keys: genomes that behave alike share one result
  RunState state_;                    // all of it in the checkpoint
  ResultCache store_;                 // results kept through a replay, used as they are asked for
  int replays_ = 0;
  std::unique_ptr<ConfirmationShots> confirmation_;   // with hill_climbing.confirmation only

  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point row_started_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_TRAINER_H_
