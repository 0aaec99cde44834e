#ifndef CGNP_COORDINATOR_DASHBOARD_RUN_LOOKUP_H_
#define CGNP_COORDINATOR_DASHBOARD_RUN_LOOKUP_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cgnp/network.h"
#include "dashboard/http_server.h"
#include "dashboard/runs_json.h"
#include "training_config.h"
#include "util/input_error.h"
#include "util/json_text.h"

namespace cgnp {

// What the endpoints about a run folder's networks (run_networks.h, one_off_evaluation.h)
// share: finding the run, its network file and the scenario it trained on, each refusing a
// request it cannot answer with the status that says why.

// A request the dashboard cannot answer, with its status; Answering makes it a JSON error.
struct Refusal {
  int status;
  std::string message;
};

// {"error": message} with `status`.
HttpResponse JsonError(int status, const std::string& message);

// The value of query parameter `key`, "" when absent.
std::string QueryParam(const HttpRequest& request, const std::string& key);

// The folder run `id` names: "folder/<name>", or "dds/<run id>", the live run's own folder,
// whose run.json names that run id (409 when no folder below --runs has it: a live run's
// networks are not on the domain); 404 for no such run.
const FolderRun& FindFolderRun(const DashboardView& view, const std::string& id);

// The network files of the run's folder, best first: best, ga_best, gen0_best.
std::vector<std::string> NetworkFiles(const FolderRun& run);

// The file `network` names in the run's folder (a file name, no folders: 400 otherwise; 404
// when absent), or, for "", its first network file (409 before it has one).
std::string ChooseNetworkFile(const FolderRun& run, const std::string& network);

// The network in `file` of the run's folder; 422 when it does not load.
std::unique_ptr<Network> LoadRunNetwork(const FolderRun& run, const std::string& file);

// A whole decimal number in [0, max] given as parameter `key`; 400 naming it otherwise.
std::uint64_t WholeNumber(const std::string& key, const std::string& text, std::uint64_t max);

// The scenario and evaluation seed the run trains on (the config and preset of its
// summary.json, else of its run.json, so a run still training has them): 409 for a folder
// with neither (or a summary without config_path and no run.json), 422 when the config does
// not load.
TrainingScenario RunScenario(const FolderRun& run);

// Whether the config file still has the bytes the run was trained with (RunScenario's
// config; the same 409).
bool ConfigUnchanged(const FolderRun& run);

// `answer()` as a 200 JSON answer; a Refusal as its error, an InputError as a 400.
template <typename Answer>
HttpResponse Answering(const Answer& answer) {
  try {
    return {200, "application/json", JsonText(answer(), 0)};
  } catch (const Refusal& refusal) {
    return JsonError(refusal.status, refusal.message);
  } catch (const InputError& e) {
    return JsonError(400, e.what());
  }
}

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_RUN_LOOKUP_H_
