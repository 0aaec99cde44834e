#ifndef CGNP_COORDINATOR_REPORT_STAGE_RUN_H_
#define CGNP_COORDINATOR_REPORT_STAGE_RUN_H_

#include <optional>
#include <string>
#include <vector>

#include "report/fitness_plot.h"
#include "report/stage.h"
#include "run_outputs/seeds_file.h"
#include "run_outputs/summary.h"
#include "training_config.h"

namespace cgnp::report {

// What identifies a stage's run; everything not given is derived from the folder.
struct StageRunOptions {
  std::string dir;                      // the stage folder (DIR/<stage>)
  std::string stage;                    // "" : the folder's name, else summary.json's name
  std::optional<std::string> config;    // the training config; else summary.json's config_path
  std::optional<std::string> preset;    // else summary.json's preset
};

// A finished training run in a stage folder, with the plan it was trained with.
struct StageRun {
  std::string dir;
  Stage stage;
  RunSummary summary;                   // summary.json
  std::vector<GenerationRow> rows;      // generations.csv
  std::string best_path;                // dir/best.textproto
  std::string config_path;
  std::string preset;                   // "" for none
  std::string derived_from;             // where config and preset came from, for the report
  TrainingPlan plan;                    // LoadTrainingPlan(config_path, preset, no seed)
  std::string networks_dir;             // configs/networks beside the config's folder
  std::string configs_dir;              // the config's folder's parent (configs/)
  std::optional<SeedsRecord> seeds;       // seeds.json, when the stage was trained with --seeds N
  // generations.csv of each seed of seeds.json, in its order; empty for a seed not done.
  std::vector<std::vector<GenerationRow>> seed_rows;

  int ga_generations() const { return plan.config.ga().generations(); }
  int hc_rounds() const { return static_cast<int>(rows.size()) - ga_generations() - 1; }
};

// Reads the stage folder: summary.json (status "done"), generations.csv, best.textproto,
// seeds.json when there is one (and each finished seed's best.textproto and
// generations.csv), and loads the plan. Sets CGNP_STAGES to the folder's parent when it is not set (the
// keeper templates load the earlier stages from it). Throws InputError naming the file for
// a folder or file that is missing or wrong, a stage that cannot be told, or a config and
// preset that are not given and not in summary.json (a summary from before config_path:
// give --config and --preset), a config changed since the run (its content hash), or ones
// that do not fit the run (generations.csv's rows, the config's name).
StageRun ReadStageRun(const StageRunOptions& options);

}  // namespace cgnp::report

#endif  // CGNP_COORDINATOR_REPORT_STAGE_RUN_H_
