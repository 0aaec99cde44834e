#include "report/stage_run.h"

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>

#include "util/input_error.h"
#include "util/text_file.h"
#include "util/text_proto.h"

namespace cgnp::report {
namespace {

namespace fs = std::filesystem;

nlohmann::json ReadJson(const std::string& path) {
  const std::string text = ReadFile(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON: " + e.what());
  }
}

std::string SummaryString(const nlohmann::json& summary, const std::string& key) {
  const auto it = summary.find(key);
  return it != summary.end() && it->is_string() ? it->get<std::string>() : "";
}

// What coordinator.log says the run was: "training NAME (config PATH, seed S, N genes,
// population P x G generations)", the last such line (a resumed run logs it again).
struct LoggedRun {
  std::string config;
  int population = 0;
  int generations = 0;
};

std::optional<LoggedRun> ReadLog(const std::string& path) {
  if (!fs::is_regular_file(path)) return std::nullopt;
  std::stringstream in(ReadFile(path));
  static const std::regex kLine(
      R"(training \S+ \(config (.+), seed \d+, \d+ genes, population (\d+) x (\d+) generations\))");
  std::optional<LoggedRun> found;
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, kLine)) found = LoggedRun{m[1], std::stoi(m[2]), std::stoi(m[3])};
  }
  return found;
}

std::vector<std::string> PresetNames(const std::string& config_path) {
  const auto config = ParseTextProtoFile<pb::TrainingConfig>(config_path);
  std::vector<std::string> names;
  for (const pb::Preset& p : config.presets()) names.push_back(p.name());
  return names;
}

// The preset of `config_path` whose GA population and generations are the logged ones
// (the presets that match must agree on the scenario).
std::string PresetFromLog(const std::string& config_path, const LoggedRun& logged, const std::string& log_path) {
  std::vector<std::string> candidates = PresetNames(config_path);
  candidates.push_back("");
  std::vector<std::string> matching;
  std::string scenario;
  bool agree = true;
  for (const std::string& name : candidates) {
    const TrainingPlan plan = LoadTrainingPlan(config_path, name, std::nullopt);
    if (plan.config.ga().population() != logged.population || plan.config.ga().generations() != logged.generations)
      continue;
    const std::string s = plan.definition.scenario().SerializeAsString();
    if (matching.empty()) scenario = s;
    else if (s != scenario) agree = false;
    matching.push_back(name);
  }
  if (matching.empty())
    throw InputError(log_path + ": no preset of " + config_path + " trains population " +
                     std::to_string(logged.population) + " x " + std::to_string(logged.generations) +
                     " generations; give --preset");
  if (!agree)
    throw InputError(log_path + ": several presets of " + config_path + " train population " +
                     std::to_string(logged.population) + " x " + std::to_string(logged.generations) +
                     " generations with different scenarios; give --preset");
  return matching.front();
}

void RequireFile(const std::string& path, const std::string& what) {
  if (!fs::is_regular_file(path)) throw InputError(path + ": missing (" + what + ")");
}

}  // namespace

double SummaryNumber(const nlohmann::json& summary, const std::string& key, double fallback) {
  const auto it = summary.find(key);
  return it != summary.end() && it->is_number() ? it->get<double>() : fallback;
}

StageRun ReadStageRun(const StageRunOptions& options) {
  StageRun run;
  run.dir = options.dir;
  while (run.dir.size() > 1 && run.dir.back() == '/') run.dir.pop_back();
  if (run.dir.empty() || !fs::is_directory(run.dir))
    throw InputError((run.dir.empty() ? std::string("--stage-dir") : run.dir) + ": no such stage folder");
  const std::string summary_path = run.dir + "/summary.json";
  RequireFile(summary_path, "the run's summary; is this a finished training's --out folder?");
  run.summary = ReadJson(summary_path);
  if (!run.summary.is_object()) throw InputError(summary_path + ": not a JSON object");
  const std::string status = SummaryString(run.summary, "status");
  if (status != "done")
    throw InputError(summary_path + ": status '" + status + "': the run did not finish (resume it first)");

  // The stage: --stage, else the folder's name, else the run's name.
  std::string name = options.stage;
  if (name.empty()) {
    const std::string folder = fs::absolute(run.dir).lexically_normal().filename().string();
    name = StageFromName(folder) ? folder : SummaryString(run.summary, "name");
  }
  const std::optional<Stage> stage = StageFromName(name);
  if (!stage)
    throw InputError(run.dir + ": " + (name.empty() ? "cannot tell the stage" : "no stage '" + name + "'") +
                     "; give --stage " + StageNames());
  run.stage = *stage;

  run.best_path = run.dir + "/best.textproto";
  RequireFile(run.best_path, "the trained network");
  const std::string csv = run.dir + "/generations.csv";
  RequireFile(csv, "fitness per generation");
  run.rows = ReadGenerations(csv);

  // The keeper templates load the earlier stages from ${CGNP_STAGES}: the pipeline folder.
  if (!std::getenv("CGNP_STAGES")) {
    const std::string parent = fs::absolute(run.dir).lexically_normal().parent_path().string();
    ::setenv("CGNP_STAGES", parent.c_str(), 0);
  }

  // The config and preset: given, else summary.json's, else coordinator.log's.
  const std::string log_path = run.dir + "/coordinator.log";
  std::optional<LoggedRun> logged;
  std::vector<std::string> sources;
  if (options.config) {
    run.config_path = *options.config;
    sources.push_back("--config");
  } else if (const std::string s = SummaryString(run.summary, "config"); !s.empty()) {
    run.config_path = s;
    sources.push_back("summary.json");
  } else if ((logged = ReadLog(log_path))) {
    run.config_path = logged->config;
    sources.push_back("coordinator.log");
  } else {
    throw InputError(summary_path + ": names no config, and " + log_path +
                     " has no 'training ... (config ...)' line; give --config FILE --preset NAME");
  }
  if (!fs::is_regular_file(run.config_path))
    throw InputError(run.config_path + ": no such training config (from " + sources.back() + "); give --config FILE");
  if (options.preset) {
    run.preset = *options.preset;
    sources.push_back("--preset");
  } else if (run.summary.contains("preset") && run.summary["preset"].is_string()) {
    run.preset = run.summary["preset"].get<std::string>();
    sources.push_back("summary.json");
  } else {
    if (!logged) logged = ReadLog(log_path);
    if (!logged)
      throw InputError(summary_path + ": names no preset, and " + log_path +
                       " has no 'training ... (population P x G generations)' line; give --preset NAME");
    run.preset = PresetFromLog(run.config_path, *logged, log_path);
    sources.push_back("coordinator.log");
  }
  run.derived_from = sources[0] == sources[1] ? sources[0] : sources[0] + ", " + sources[1];
  run.plan = LoadTrainingPlan(run.config_path, run.preset, std::nullopt);
  run.networks_dir = JoinPath(DirectoryOf(run.config_path), "../networks");

  // Does the run fit the plan?
  const std::string preset_text = run.preset.empty() ? "no preset" : "preset '" + run.preset + "'";
  const std::string summary_name = SummaryString(run.summary, "name");
  if (!summary_name.empty() && summary_name != run.plan.config.name())
    throw InputError(summary_path + ": the run is '" + summary_name + "', but " + run.config_path + " trains '" +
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
