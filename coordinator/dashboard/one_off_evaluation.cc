#include "dashboard/one_off_evaluation.h"

#include <memory>
#include <string>

#include "cgnp/network_io.h"
#include "dashboard/evaluate_request.h"
#include "dashboard/network_edits.h"
#include "dashboard/run_lookup.h"
#include "scenarios/evaluation.h"
#include "scenarios/scenario_types.h"
#include "util/text_proto.h"

namespace cgnp {
namespace {

using nlohmann::json;

constexpr char kWhere[] = "in-process on the dashboard's host (not on the DDS workers)";

std::unique_ptr<Network> BuildEdited(const pb::Network& edited) {
  BuildContext context;
  context.file = "edited network";
  return BuildNetwork(edited, context);
}

// The scenario with `shots` shots, or its own count bounded by kMaxEvaluateShots; a scenario
// without shots (a pursuit's runs, a rotation's) is evaluated whole, as one training task is.
pb::Scenario WithShots(pb::Scenario scenario, const std::optional<int>& shots, json& count) {
  const ScenarioType* type = FindScenarioType(scenario.kind_case());
  if (type == nullptr) throw Refusal{422, "the run's scenario names no kind"};
  if (!type->set_shots) {
    if (shots) throw InputError("shots: a " + type->name + " scenario has no shots; leave it out");
    count = nullptr;
    return scenario;
  }
  const int n = shots.value_or(std::min(type->size(scenario).count, kMaxEvaluateShots));
  type->set_shots(scenario, n);
  count = n;
  return scenario;
}

json Evaluated(const DashboardView& view, const EvaluateRequest& ask) {
  const FolderRun& run = FindFolderRun(view, ask.id);
  const std::string file = ChooseNetworkFile(run, ask.network);
  const std::unique_ptr<Network> original = LoadRunNetwork(run, file);
  const pb::Network edited_proto = EditNetwork(NetworkToProto(*original, true), ask.edits);
  const std::unique_ptr<Network> edited = BuildEdited(edited_proto);
  const TrainingScenario trained = RunScenario(run);
  json shots;
  const pb::Scenario scenario = WithShots(trained.scenario, ask.shots, shots);
  const std::uint64_t seed = ask.seed.value_or(trained.evaluation_seed);
  return {{"id", ask.id}, {"file", file}, {"where", kWhere},
          {"scenario", FindScenarioType(scenario.kind_case())->name}, {"shots", shots}, {"seed", seed},
          {"scenario_text", ToTextProto(scenario)}, {"config_unchanged", ConfigUnchanged(run)},
          {"original", EvaluationToJson(Evaluate(original.get(), scenario, seed))},
          {"edited", EvaluationToJson(Evaluate(edited.get(), scenario, seed))},
          {"edited_text", NetworkToText(edited_proto)}};
}

}  // namespace

HttpResponse OneOffEvaluations::Answer(const DashboardView& view, const HttpRequest& request) {
  std::unique_lock<std::mutex> lock(busy_, std::try_to_lock);
  if (!lock.owns_lock())
    return JsonError(429, "another one-off evaluation is running on the dashboard's host; try again when it ends");
  return Answering([&] { return Evaluated(view, ParseEvaluateRequest(request.body)); });
}

HttpResponse EvaluationsOff() {
  return JsonError(403, "one-off evaluations are off: start the dashboard with --allow-eval to evaluate edited "
                        "networks (in-process, on the dashboard's host)");
}

}  // namespace cgnp
