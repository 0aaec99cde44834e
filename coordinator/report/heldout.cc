#include "report/heldout.h"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <memory>

#include "cgnp/network_io.h"
#include "cgnp/thesis_networks.h"
#include "run_outputs/network_files.h"
#include "scenarios/evaluation.h"
#include "scenarios/scenario_types.h"
#include "scenarios/shot_scenarios.h"
#include "util/text_file.h"
#include "util/thread_pool.h"

namespace cgnp::report {

std::vector<HeldoutController> RunControllers(const std::string& dir, const std::string& key_prefix) {
  std::vector<HeldoutController> controllers;
  for (const auto& [key, file] : {std::pair{"gen0_best", kGen0BestNetworkFile}, std::pair{"ga_best", kGaBestNetworkFile}}) {
    const std::string path = JoinPath(dir, file);
    if (std::filesystem::is_regular_file(path)) controllers.push_back({key_prefix + key, path, std::nullopt});
  }
  controllers.push_back({key_prefix + "trained", JoinPath(dir, kBestNetworkFile), std::nullopt});
  return controllers;
}

std::vector<HeldoutController> ReferenceControllers(Stage stage, const std::string& configs_dir) {
  std::vector<HeldoutController> controllers;
  auto reference = [&](const std::string& key) {
    controllers.push_back({key, JoinPath(configs_dir, "networks/" + key + ".textproto"), std::nullopt});
  };
  auto thesis = [&](const std::string& key) {
    controllers.push_back({key, JoinPath(configs_dir, ThesisNetworkOf(key).path), std::nullopt});
  };
  switch (stage) {
    case Stage::kPursuit: reference("fuzzy_pursuit"); break;
    case Stage::kRotation: reference("appendix_b_rotation"); break;
    case Stage::kDefending:
      reference("pong_keeper");
      reference("still_keeper");
      thesis("appendix_c_defending");
      break;
    case Stage::kKeeper:
    case Stage::kKeeperThesisConditions:
      reference("pong_keeper");
      reference("still_keeper");
      reference("keeper_home");
      thesis("appendix_d_reduced");
      break;
  }
  return controllers;
}

bool IsThesisNetwork(const std::string& key) {
  const auto& all = ThesisNetworks();
  return std::any_of(all.begin(), all.end(), [&](const ThesisNetwork& n) { return n.key == key; });
}

pb::Scenario HeldoutScenario(const pb::Scenario& scenario, const pb::Scenario& judged) {
  pb::Scenario heldout = scenario;
  const ScenarioType* type = FindScenarioType(scenario.kind_case());
  if (type && type->set_shots) type->set_shots(heldout, kHeldoutShots);
  if (type && type->set_episode_shots) type->set_episode_shots(heldout, kHeldoutEpisodeShots);
  if (type && type->mutable_shot && judged.kind_case() == scenario.kind_case()) {
    pb::Scenario rule_of = judged;
    type->mutable_shot(heldout)->set_outcome_rule(type->mutable_shot(rule_of)->outcome_rule());
  }
  return heldout;
}

nlohmann::json UnderThesisRule(nlohmann::json m) {
  const auto tts = m.find(shot_metric::kTouchedThenScored);
  if (tts == m.end()) return m;
  const double saves = m.at(shot_metric::kSaves).get<double>() + tts->get<double>();
  const double shots = m.at(shot_metric::kShots).get<double>();
  m[shot_metric::kSaves] = saves;
  m[shot_metric::kGoals] = m.at(shot_metric::kGoals).get<double>() - tts->get<double>();
  if (shots > 0) m[shot_metric::kSaveRate] = saves / shots;
  m.erase(tts);
  return m;
}

std::vector<std::string> HeldoutMetrics(const pb::Scenario& scenario) {
  const ScenarioType* type = FindScenarioType(scenario.kind_case());
  return type ? type->heldout_metrics : std::vector<std::string>{};
}

MainFigure MainFigureOf(const pb::Scenario& scenario) {
  const ScenarioType* type = FindScenarioType(scenario.kind_case());
  if (type && !type->main_rate.empty()) return {type->main_rate, true};
  return {kFitness, false};
}

std::vector<MainFigure> JudgedFiguresOf(const pb::Scenario& scenario) {
  std::vector<MainFigure> figures = {MainFigureOf(scenario)};
  if (figures.front().metric != kFitness) figures.push_back({kFitness, false});
  return figures;
}

std::vector<nlohmann::json> EvaluateControllers(const pb::Scenario& scenario,
                                                const std::vector<HeldoutController>& controllers, std::uint64_t seed) {
  // Load every network first, so that a missing file is reported before any evaluation.
  std::vector<std::unique_ptr<Network>> networks;
  for (const HeldoutController& c : controllers)
    networks.push_back(c.network ? BuildNetwork(*c.network, BuildContext{c.path, "", DirectoryOf(c.path), 0})
                                 : LoadNetwork(c.path));
  const std::vector<std::string> metrics = HeldoutMetrics(scenario);
  std::vector<nlohmann::json> results(controllers.size());
  std::vector<std::exception_ptr> errors(controllers.size());
  {
    ThreadPool pool(std::max(1, std::min(UsableCores(), static_cast<int>(controllers.size()))));
    for (size_t i = 0; i < controllers.size(); ++i)
      pool.Submit([&, i] {
        try {
          const Evaluation e = Evaluate(networks[i].get(), scenario, seed);
          nlohmann::json result = {{kFitness, e.fitness}};
          for (const std::string& name : metrics) {
            const auto it = e.metrics.find(name);
            if (it != e.metrics.end()) result[name] = it->second;
          }
          results[i] = std::move(result);
        } catch (...) {
          errors[i] = std::current_exception();
        }
      });
    pool.Wait();
  }
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
  return results;
}

nlohmann::json HeldoutJson(Stage stage, const pb::Scenario& scenario, std::uint64_t seed,
                           const std::vector<HeldoutController>& controllers, const std::vector<nlohmann::json>& results) {
  nlohmann::json out = nlohmann::json::object();
  out["stage"] = StageName(stage);
  out["seed"] = seed;
  if (const ScenarioType* type = FindScenarioType(scenario.kind_case())) {
    const ScenarioSize size = type->size(scenario);
    out["scenario"] = type->name;
    out[size.unit] = size.count;
  }
  for (size_t i = 0; i < controllers.size() && i < results.size(); ++i) out[controllers[i].key] = results[i];
  return out;
}

}  // namespace cgnp::report
