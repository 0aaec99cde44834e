#ifndef CGNP_WORKER_SCENARIOS_SCENARIO_TYPES_H_
#define CGNP_WORKER_SCENARIOS_SCENARIO_TYPES_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "proto/scenario.pb.h"
#include "scenarios/evaluation.h"
#include "scenarios/resolver.h"
#include "task/shot_block.h"

namespace cgnp {

// How big a scenario is, as reports count it: {"shots", 1000}, {"runs", 480}, {"robots", 40}.
struct ScenarioSize {
  std::string unit;
  int count;
};

// One column of a report's table of evaluations: `header` over the metric `metric` (or
// "fitness", kFitness) shown as `shown`, with " of <metric `of`>" after it when `of` is set.
struct ReportColumn {
  enum class Shown { kFixed, kPercent, kSignificant };
  std::string header;
  std::string metric;
  Shown shown;
  int digits;          // decimals (kFixed, kPercent) or significant digits
  std::string of = {};
};

// The fitness column, as every table shows it.
inline ReportColumn FitnessColumn() { return {"fitness", kFitness, ReportColumn::Shown::kSignificant, 6}; }

// What a picture of an episode records: the trails of the first `max_cuts` cut-delimited
// stretches (negative: all) of `first` (when set: a shorter scenario whose episode begins
// as the whole one's, for scenarios that never cut) or else of the whole scenario, and the
// sentence saying what is drawn.
struct EpisodePlan {
  int max_cuts = -1;
  std::optional<pb::Scenario> first;
  std::string drawn;   // "the first 10 of 200 shots", "test 1 of 5: 96 runs", "40 robots"
};

// A scenario type: everything the trainer, the pictures and the reports know about one
// kind of scenario. To add a scenario, add its message to the Scenario `kind` oneof in
// scenario.proto, write its file in worker/scenarios/ (its run, its defaults and its
// metric names, and the descriptor), and add a row to the table in scenario_types.cc;
// evaluation, configs, pictures and reports need no change.
struct ScenarioType {
  pb::Scenario::KindCase kind_case;
  std::string name;   // the oneof field, as in files, heldout.json and captions: "goal_keeper"
  // Evaluate's contract (evaluation.h), on a scenario of this kind.
  std::function<Evaluation(const Network*, const pb::Scenario&, std::uint64_t seed, EpisodeRecorder*)> run;
  // Fills this kind's unset fields with their defaults and checks their ranges (resolver.h).
  std::function<void(pb::Scenario&, const Resolver&)> resolve;
  std::function<ScenarioSize(const pb::Scenario&)> size;
  // Sets the number of shots; null for a scenario without shots.
  std::function<void(pb::Scenario&, int shots)> set_shots;
  // Its shot distribution, to change (calibrate's --shot); null for a scenario without shots.
  std::function<pb::ShotDistribution*(pb::Scenario&)> mutable_shot;
  // Splits its shots into independent episodes of `shots` each, whatever the scenario set
  // (held-out evaluations judge every keeper in the same episodes, however it trained); null
  // for a scenario whose every shot or run starts afresh already.
  std::function<void(pb::Scenario&, int shots)> set_episode_shots;
  // One sentence for a report's settings: "goal_defending: 1000 shots, each ...".
  std::function<std::string(const pb::Scenario&)> describe;
  // What a caption says after the fitness: ", save_rate 0.990 (990 saves, ...)".
  std::function<std::string(const Evaluation&)> results;
  // What a picture draws; `all`: every shot (goal scenarios), not only the first few.
  std::function<EpisodePlan(const pb::Scenario&, bool all)> episode;
  // The metrics a held-out evaluation keeps (heldout.json), in order, and its table's
  // columns after the controller's name.
  std::vector<std::string> heldout_metrics;
  std::vector<ReportColumn> heldout_columns;
  // Shot slices (shot_blocks.h), for a scenario whose runs are independent: the records of
  // the runs of a block, and the evaluation from every run's records in run order; `run` is
  // reduce_blocks(run_block(every run)). Null for a scenario whose runs share state, with
  // `not_sliced` saying what they share.
  std::function<std::vector<double>(const Network*, const pb::Scenario&, std::uint64_t seed, const ShotBlock&)>
      run_block;
  std::function<Evaluation(const pb::Scenario&, const std::vector<double>& records)> reduce_blocks;
  std::string not_sliced;
  // The rate a stage on this scenario is judged by in reports ("save_rate"); empty: its
  // fitness.
  std::string main_rate;
};

// Every scenario type, in the order messages list them.
const std::vector<const ScenarioType*>& ScenarioTypes();
// The type of a scenario by its `kind` oneof, or null when none is set.
const ScenarioType* FindScenarioType(pb::Scenario::KindCase kind_case);
// "target_pursuit, target_rotation, goal_defending, goal_keeper", for messages.
std::string ScenarioNames();

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_SCENARIO_TYPES_H_
