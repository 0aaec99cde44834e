#include "report/stage_run.h"

#include <cstdlib>
#include <filesystem>

#include "run_outputs/network_files.h"
#include "util/hash.h"
#include "util/input_error.h"
#include "util/text_file.h"

namespace cgnp::report {
namespace {

namespace fs = std::filesystem;

void RequireFile(const std::string& path, const std::string& what) {
  if (!fs::is_regular_file(path)) throw InputError(path + ": missing (" + what + ")");
}

// Where the config came from: --config, else the path the run recorded, if the file there
// is still the one it was trained with.
struct ConfigChoice {
  std::string path;
  std::string source;
};

ConfigChoice ChooseConfig(const StageRunOptions& options, const RunSummary& summary, const std::string& summary_path) {
  if (options.config) {
    if (!fs::is_regular_file(*options.config))
      throw InputError(*options.config + ": no such training config (from --config)");
    return {*options.config, "--config"};
  }
  if (summary.config_path.empty())
    throw InputError(summary_path + ": names no config_path (written before summary schema " +
                     std::to_string(kSummarySchemaVersion) + "); give --config FILE --preset NAME");
  const std::string& path = summary.config_path;
  if (!fs::is_regular_file(path))
    throw InputError(path + ": no such training config (summary.json's config_path); give --config FILE");
  const std::string hash = Hex64(Fnv1a64(ReadFile(path)));
  if (!summary.config_content_hash.empty() && hash != summary.config_content_hash)
    throw InputError(path + ": changed since the run was trained (content hash " + hash + ", " + summary_path +
                     " says " + summary.config_content_hash + "); give --config FILE to report with it anyway");
  return {path, "summary.json"};
}

struct PresetChoice {
  std::string name;
  std::string source;
};

PresetChoice ChoosePreset(const StageRunOptions& options, const RunSummary& summary, const std::string& summary_path) {
  if (options.preset) return {*options.preset, "--preset"};
  if (summary.preset) return {*summary.preset, "summary.json"};
  throw InputError(summary_path + ": names no preset; give --preset NAME ('' for none)");
}

}  // namespace

StageRun ReadStageRun(const StageRunOptions& options) {
  StageRun run;
  run.dir = options.dir;
  while (run.dir.size() > 1 && run.dir.back() == '/') run.dir.pop_back();
  if (run.dir.empty() || !fs::is_directory(run.dir))
    throw InputError((run.dir.empty() ? std::string("--stage-dir") : run.dir) + ": no such stage folder");
  const std::string summary_path = run.dir + "/summary.json";
  RequireFile(summary_path, "the run's summary; is this a finished training's --out folder?");
  run.summary = ReadSummary(summary_path);
  if (!run.summary.done())
    throw InputError(summary_path + ": status '" + run.summary.status + "': the run did not finish (resume it first)");

  // The stage: --stage, else the folder's name, else the run's name.
  std::string name = options.stage;
  if (name.empty()) {
    const std::string folder = fs::absolute(run.dir).lexically_normal().filename().string();
    name = StageFromName(folder) ? folder : run.summary.name;
  }
  const std::optional<Stage> stage = StageFromName(name);
  if (!stage)
    throw InputError(run.dir + ": " + (name.empty() ? "cannot tell the stage" : "no stage '" + name + "'") +
                     "; give --stage " + StageNames());
  run.stage = *stage;

  run.best_path = JoinPath(run.dir, kBestNetworkFile);
  RequireFile(run.best_path, "the trained network");
  const std::string csv = run.dir + "/generations.csv";
  RequireFile(csv, "fitness per generation");
  run.rows = ReadGenerations(csv);

  // The keeper templates load the earlier stages from ${CGNP_STAGES}: the pipeline folder.
  if (!std::getenv("CGNP_STAGES")) {
    const std::string parent = fs::absolute(run.dir).lexically_normal().parent_path().string();
    ::setenv("CGNP_STAGES", parent.c_str(), 0);
  }

  // The config and preset: given, else summary.json's.
  const ConfigChoice config = ChooseConfig(options, run.summary, summary_path);
  const PresetChoice preset = ChoosePreset(options, run.summary, summary_path);
  run.config_path = config.path;
  run.preset = preset.name;
  run.derived_from = config.source == preset.source ? config.source : config.source + ", " + preset.source;
  run.plan = LoadTrainingPlan(run.config_path, run.preset, std::nullopt, run.summary.optimizer);
  run.configs_dir = JoinPath(DirectoryOf(run.config_path), "..");
  run.networks_dir = JoinPath(run.configs_dir, "networks");

  // Several training seeds: each finished seed's folder is an ordinary run folder.
  const std::string seeds_path = JoinPath(run.dir, kSeedsFile);
  if (fs::is_regular_file(seeds_path)) {
    run.seeds = ReadSeeds(seeds_path);
    for (const SeedRun& seed : run.seeds->seeds) {
      run.seed_rows.emplace_back();
      if (!seed.done()) continue;
      const std::string dir = JoinPath(run.dir, seed.dir);
      RequireFile(JoinPath(dir, kBestNetworkFile), "seed " + std::to_string(seed.seed) + "'s trained network");
      RequireFile(JoinPath(dir, kGenerationsFile), "seed " + std::to_string(seed.seed) + "'s fitness per generation");
      run.seed_rows.back() = ReadGenerations(JoinPath(dir, kGenerationsFile));
    }
  }

  // Does the run fit the plan?
  const std::string preset_text = run.preset.empty() ? "no preset" : "preset '" + run.preset + "'";
  if (!run.summary.name.empty() && run.summary.name != run.plan.config.name())
    throw InputError(summary_path + ": the run is '" + run.summary.name + "', but " + run.config_path + " trains '" +
                     run.plan.config.name() + "'; give the run's --config");
  const int g = run.ga_generations();
  const int max_rounds = run.plan.config.hill_climbing().enabled() ? run.plan.config.hill_climbing().max_rounds() : 0;
  const int rows = static_cast<int>(run.rows.size());
  if (rows < g + 1 || rows > g + 1 + max_rounds)
    throw InputError(csv + ": " + std::to_string(rows) + " rows, but " + run.config_path + " with " + preset_text +
                     " trains generations 0.." + std::to_string(g) + " and at most " + std::to_string(max_rounds) +
                     " hill-climbing rounds; give the run's --config and --preset");
  return run;
}

}  // namespace cgnp::report
