#include "report/heldout.h"

#include <future>
#include <memory>

#include "cgnp/network_io.h"
#include "scenarios/evaluation.h"
#include "util/text_file.h"

namespace cgnp::report {

std::vector<HeldoutController> HeldoutControllers(Stage stage, const std::string& best_path,
                                                  const std::string& networks_dir) {
  std::vector<HeldoutController> controllers = {{"trained", best_path}};
  auto reference = [&](const std::string& key) {
    controllers.push_back({key, JoinPath(networks_dir, key + ".textproto")});
  };
  switch (stage) {
    case Stage::kPursuit: reference("fuzzy_pursuit"); break;
    case Stage::kRotation: reference("appendix_b_rotation"); break;
    case Stage::kDefending:
    case Stage::kKeeper:
    case Stage::kKeeperThesisConditions:
      reference("pong_keeper");
      reference("still_keeper");
      break;
  }
  return controllers;
}

pb::Scenario HeldoutScenario(Stage stage, const pb::Scenario& scenario) {
  pb::Scenario heldout = scenario;
  if (IsGoalStage(stage)) {
    if (heldout.has_goal_defending()) heldout.mutable_goal_defending()->set_shots(kHeldoutShots);
    if (heldout.has_goal_keeper()) heldout.mutable_goal_keeper()->set_shots(kHeldoutShots);
  }
  return heldout;
}

std::vector<std::string> HeldoutMetrics(const pb::Scenario& scenario) {
  switch (scenario.kind_case()) {
    case pb::Scenario::kGoalDefending: return {"shots", "saves", "goals", "timeouts", "save_rate"};
    case pb::Scenario::kGoalKeeper:
      return {"shots", "saves", "goals", "timeouts", "save_rate", "time_in_front_s", "displacements", "recoveries"};
    case pb::Scenario::kTargetPursuit: return {"runs", "reached", "reached_share", "mean_time_to_reach_s"};
    case pb::Scenario::kTargetRotation: return {"robots", "final_abs_angle_deg_mean"};
    case pb::Scenario::KIND_NOT_SET: break;
  }
  return {};
}

nlohmann::json EvaluateHeldout(Stage stage, const pb::Scenario& scenario,
                               const std::vector<HeldoutController>& controllers, std::uint64_t seed) {
  // Load every network first, so that a missing file is reported before any evaluation.
  std::vector<std::unique_ptr<Network>> networks;
  for (const HeldoutController& c : controllers) networks.push_back(LoadNetwork(c.path));
  std::vector<std::future<Evaluation>> runs;
  for (const auto& network : networks)
    runs.push_back(std::async(std::launch::async, [&scenario, seed, n = network.get()] {
      return Evaluate(n, scenario, seed);
    }));
  const std::vector<std::string> metrics = HeldoutMetrics(scenario);
  nlohmann::json out = nlohmann::json::object();
  out["stage"] = StageName(stage);
  out["seed"] = seed;
  switch (scenario.kind_case()) {
    case pb::Scenario::kGoalDefending: out["scenario"] = "goal_defending"; out["shots"] = scenario.goal_defending().shots(); break;
    case pb::Scenario::kGoalKeeper: out["scenario"] = "goal_keeper"; out["shots"] = scenario.goal_keeper().shots(); break;
    case pb::Scenario::kTargetPursuit: {
      const pb::TargetPursuit& p = scenario.target_pursuit();
      out["scenario"] = "target_pursuit";
      out["runs"] = p.columns() * p.rows() * p.headings() * p.ball_positions();
      break;
    }
    case pb::Scenario::kTargetRotation: out["scenario"] = "target_rotation"; out["robots"] = scenario.target_rotation().robots(); break;
    case pb::Scenario::KIND_NOT_SET: break;
  }
  for (size_t i = 0; i < controllers.size(); ++i) {
    const Evaluation e = runs[i].get();
    nlohmann::json result = {{"fitness", e.fitness}};
    for (const std::string& name : metrics) {
      const auto it = e.metrics.find(name);
      if (it != e.metrics.end()) result[name] = it->second;
    }
    out[controllers[i].key] = result;
  }
  return out;
}

}  // namespace cgnp::report
