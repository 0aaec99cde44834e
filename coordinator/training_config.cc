#include "training_config.h"

#include <cmath>
#include <filesystem>

#include "cgnp/genome.h"
#include "cgnp/network_io.h"
#include "dds/sample_limits.h"
#include "optimizer/optimizer.h"
#include "scenarios/scenario_config.h"
#include "scenarios/scenario_types.h"
#include "scenarios/shot_blocks.h"
#include "shot_slicing.h"
#include "util/hash.h"
#include "util/input_error.h"
#include "util/text_file.h"
#include "util/text_proto.h"

namespace cgnp {
namespace {

void Require(bool ok, const std::string& file, const std::string& field, const std::string& what) {
  if (!ok) throw InputError(file + ": " + field + ": " + what);
}

// Defaults: the thesis's settings (Sections 7.1.3-7.4.3: pCrossover 0.6, pMutation 0.08,
// 120 x 40), hill climbing on the top 5% for at most 20 rounds. Generations and the
// probabilities may be 0 (`optional`: the default only when unset); a population may not.
void ResolveGa(pb::GaSettings& ga, const std::string& file) {
  if (ga.population() == 0) ga.set_population(120);
  if (!ga.has_generations()) ga.set_generations(40);
  if (!ga.has_p_crossover()) ga.set_p_crossover(0.6);
  if (!ga.has_p_mutation()) ga.set_p_mutation(0.08);
  if (!ga.has_elitism()) ga.set_elitism(true);
  Require(ga.population() >= 2 && ga.population() <= 100000, file, "ga.population", "must be 2..100000");
  Require(ga.generations() >= 0 && ga.generations() <= 100000, file, "ga.generations", "must be 0..100000");
  Require(ga.p_crossover() >= 0 && ga.p_crossover() <= 1, file, "ga.p_crossover", "must be in [0, 1]");
  Require(ga.p_mutation() >= 0 && ga.p_mutation() <= 1, file, "ga.p_mutation", "must be in [0, 1]");
  // The default optimizer stays "": a name filled in here would change every config's hash.
  const OptimizerType* optimizer = FindOptimizerType(ga.optimizer());
  Require(optimizer != nullptr, file, "ga.optimizer", "no such optimizer (there is: " + OptimizerNames() + ")");
  if (!optimizer->resolve) return;
  try {
    optimizer->resolve(ga);
  } catch (const InputError& e) {
    throw InputError(file + ": " + e.what());
  }
}

void ResolveHillClimbing(pb::HillClimbing& hc, const std::string& file) {
  if (!hc.has_enabled()) hc.set_enabled(true);
  if (hc.top_fraction() == 0) hc.set_top_fraction(0.05);
  if (hc.max_rounds() == 0) hc.set_max_rounds(20);
  Require(hc.top_fraction() > 0 && hc.top_fraction() <= 1, file, "hill_climbing.top_fraction", "must be in (0, 1]");
  Require(hc.max_rounds() > 0 && hc.max_rounds() <= 100000, file, "hill_climbing.max_rounds", "must be 1..100000");
  pb::Confirmation& c = *hc.mutable_confirmation();
  if (c.seeds().empty()) {
    hc.clear_confirmation();
    return;
  }
  if (c.tries() == 0) c.set_tries(3);
  Require(c.tries() >= 1 && c.tries() <= 100, file, "hill_climbing.confirmation.tries", "must be 1..100");
  Require(c.shots() >= 0 && c.shots() <= 1000000, file, "hill_climbing.confirmation.shots", "must be 0..1000000");
  Require(c.seeds().size() <= 100, file, "hill_climbing.confirmation.seeds", "at most 100");
}

void ResolveDispatch(pb::DispatchSettings& d, const std::string& file) {
  if (d.reassign_bound_s() == 0) d.set_reassign_bound_s(5);
  if (d.max_task_failures() == 0) d.set_max_task_failures(3);
  if (d.no_worker_timeout_s() == 0) d.set_no_worker_timeout_s(60);
  if (d.batch_size() == 0) d.set_batch_size(16);
  Require(d.task_timeout_s() >= 0, file, "dispatch.task_timeout_s", "must be >= 0 (0: adaptive)");
  Require(d.reassign_bound_s() > 0, file, "dispatch.reassign_bound_s", "must be > 0");
  Require(d.max_task_failures() >= 1, file, "dispatch.max_task_failures", "must be >= 1");
  Require(d.no_worker_timeout_s() > 0, file, "dispatch.no_worker_timeout_s", "must be > 0");
  Require(d.batch_size() >= 1 && d.batch_size() <= 4096, file, "dispatch.batch_size", "must be 1..4096");
  Require(d.verify_fraction() >= 0 && d.verify_fraction() <= 1, file, "dispatch.verify_fraction", "must be in [0, 1]");
}

const pb::Preset* FindPreset(const pb::TrainingConfig& config, const std::string& name) {
  for (const pb::Preset& p : config.presets())
    if (p.name() == name) return &p;
  return nullptr;
}

std::string PresetNames(const pb::TrainingConfig& config) {
  std::string names;
  for (const pb::Preset& p : config.presets()) names += (names.empty() ? "" : ", ") + p.name();
  return names.empty() ? "none" : names;
}

// The config in `path` with `preset_name` applied to its ga and hill_climbing and its
// presets cleared; `overrides` gets its scenario_overrides and the preset's scenario.
pb::TrainingConfig ParseConfig(const std::string& path, const std::string& text, const std::string& preset_name,
                               pb::Scenario& overrides) {
  pb::TrainingConfig config;
  ParseTextProto(text, path, &config);
  overrides = config.scenario_overrides();
  config.clear_scenario_overrides();
  if (!preset_name.empty()) {
    const pb::Preset* preset = FindPreset(config, preset_name);
    if (!preset) throw InputError(path + ": no preset '" + preset_name + "' (presets: " + PresetNames(config) + ")");
    config.mutable_ga()->MergeFrom(preset->ga());
    config.mutable_hill_climbing()->MergeFrom(preset->hill_climbing());
    overrides.MergeFrom(preset->scenario());
  }
  config.clear_presets();
  return config;
}

// The scenario file of `config` (in `path`'s folder) with `overrides`, resolved.
pb::Scenario ResolvedScenario(const std::string& path, const pb::TrainingConfig& config, const pb::Scenario& overrides) {
  Require(!config.scenario().empty(), path, "scenario", "names no scenario");
  const std::string file = JoinPath(DirectoryOf(path), config.scenario());
  pb::Scenario scenario = ParseTextProtoFile<pb::Scenario>(file);
  scenario.MergeFrom(overrides);
  return ResolveScenario(scenario, file);
}

}  // namespace

TrainingScenario LoadTrainingScenario(const std::string& path, const std::string& preset) {
  pb::Scenario overrides;
  const pb::TrainingConfig config = ParseConfig(path, ReadFile(path), preset, overrides);
  return {ResolvedScenario(path, config, overrides), config.evaluation_seed()};
}

TrainingPlan LoadTrainingPlan(const std::string& path, const std::string& preset_name,
                              std::optional<std::uint64_t> seed, const std::optional<std::string>& optimizer) {
  TrainingPlan plan;
  plan.preset = preset_name;
  const std::string text = ReadFile(path);
  plan.config_path = std::filesystem::absolute(path).lexically_normal().string();
  plan.config_content_hash = Hex64(Fnv1a64(text));
  pb::Scenario scenario_overrides;
  plan.config = ParseConfig(path, text, preset_name, scenario_overrides);
  pb::TrainingConfig& config = plan.config;
  if (seed) config.set_seed(*seed);
  plan.optimizer_override = optimizer;
  if (optimizer) config.mutable_ga()->set_optimizer(*optimizer);
  ResolveGa(*config.mutable_ga(), path);
  ResolveHillClimbing(*config.mutable_hill_climbing(), path);
  ResolveDispatch(*config.mutable_dispatch(), path);
  Require(!config.network().empty(), path, "network", "names no network template");
  Require(!config.scenario().empty(), path, "scenario", "names no scenario");
  if (config.name().empty()) config.set_name("run");

  const auto network = LoadNetwork(JoinPath(DirectoryOf(path), config.network()));
  pb::RunDefinition& d = plan.definition;
  d.set_name(config.name());
  *d.mutable_network() = NetworkToProto(*network, /*inline_files=*/true);
  *d.mutable_scenario() = ResolvedScenario(path, config, scenario_overrides);
  d.set_evaluation_seed(config.evaluation_seed());
  for (const std::uint64_t seed : config.hill_climbing().confirmation().seeds())
    Require(seed != config.evaluation_seed(), path, "hill_climbing.confirmation.seeds",
            "must not hold the training's evaluation_seed (" + std::to_string(seed) + ")");
  if (config.hill_climbing().confirmation().shots() > 0) {
    const ScenarioType* type = FindScenarioType(d.scenario().kind_case());
    Require(type && type->set_shots, path, "hill_climbing.confirmation.shots", "only for a scenario of shots");
  }
  d.set_genome_length(static_cast<int>(ListGenes(*network).size()));
  Require(d.genome_length() > 0, path, "network", "the template has no optimised genes");
  // Workers parse the definition with protobuf's binary parser and its limits: what would not
  // reach them is refused here, naming the config, rather than failing on every worker.
  const std::string serialised = d.SerializeAsString();
  if (pb::RunDefinition sent; !sent.ParseFromString(serialised))
    throw InputError(path + ": network: the run definition would not parse on a worker (nested too deep or too large)");
  // Workers drop larger samples (dds/sample_limits.h; a definition sample has the header of
  // a batch), in-process runs refuse them alike.
  if (serialised.size() + dds::kBatchOverheadBytes > dds::kMaxSampleBytes)
    throw InputError(path + ": network: the run definition takes " + std::to_string(serialised.size()) +
                     " bytes; workers take samples of at most " + std::to_string(dds::kMaxSampleBytes) +
                     " bytes, header included");
  if (dds::TaskBatchBytes(1, static_cast<std::size_t>(d.genome_length())) > dds::kMaxSampleBytes)
    throw InputError(path + ": network: a genome of " + std::to_string(d.genome_length()) +
                     " genes does not fit in one task sample (" + std::to_string(dds::kMaxSampleBytes) + " bytes)");
  CheckShotSlices(config.dispatch(), d.scenario(), path);
  plan.config_hash = Hex64(Fnv1a64(config.SerializeAsString() + d.SerializeAsString()));
  return plan;
}

int ShotSlices(const pb::DispatchSettings& d) {
  if (d.has_shot_slices_auto() && d.shot_slices_auto()) return 0;
  return d.has_shot_slices() ? d.shot_slices() : 1;
}

void SetShotSlices(const std::string& text, const std::string& where, pb::DispatchSettings& d) {
  if (text == "auto") {
    d.set_shot_slices_auto(true);
    return;
  }
  const bool digits = !text.empty() && text.size() <= 3 && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits) throw InputError(where + ": '" + text + "' is neither auto nor a number of slices (1..256)");
  d.set_shot_slices(std::stoi(text));
}

void CheckShotSlices(const pb::DispatchSettings& d, const pb::Scenario& scenario, const std::string& where) {
  const int k = ShotSlices(d);
  Require(k >= 0 && k <= SlicingEvaluator::kMaxSlices && !(d.has_shot_slices() && k == 0), where,
          "dispatch.shot_slices", "must be 1..256 (or shot_slices_auto: true)");
  if (k != 1 && !HasIndependentRuns(scenario))
    throw InputError(where + ": dispatch.shot_slices" + std::string(k == 0 ? "_auto" : "") + ": " +
                     WhyNotSliceable(scenario) + "; only target pursuit's runs are independent");
}

}  // namespace cgnp
