#include "dashboard/run_networks.h"

#include <memory>
#include <string>

#include "dashboard/network_graph.h"
#include "dashboard/replay.h"
#include "dashboard/run_lookup.h"
#include "util/text_proto.h"

namespace cgnp {

using nlohmann::json;

HttpResponse NetworkAnswer(const DashboardView& view, const HttpRequest& request) {
  return Answering([&] {
    const std::string id = QueryParam(request, "id");
    const FolderRun& run = FindFolderRun(view, id);
    const std::string file = ChooseNetworkFile(run, QueryParam(request, "network"));
    return json{{"id", id}, {"file", file}, {"files", NetworkFiles(run)}, {"graph", NetworkGraph(*LoadRunNetwork(run, file))}};
  });
}

HttpResponse ReplayAnswer(const DashboardView& view, const HttpRequest& request) {
  return Answering([&] {
    const std::string id = QueryParam(request, "id");
    const FolderRun& run = FindFolderRun(view, id);
    const std::string file = ChooseNetworkFile(run, QueryParam(request, "network"));
    const std::unique_ptr<Network> network = LoadRunNetwork(run, file);
    const TrainingScenario trained = RunScenario(run);
    const std::string shot = QueryParam(request, "shot"), seed = QueryParam(request, "seed");
    const int index = shot.empty() ? 0 : static_cast<int>(WholeNumber("shot", shot, 100000000));
    const std::uint64_t evaluation_seed = seed.empty() ? trained.evaluation_seed : WholeNumber("seed", seed, UINT64_MAX);
    json answer = Replay(*network, trained.scenario, evaluation_seed, index);
    answer.update({{"id", id}, {"file", file}, {"scenario_text", ToTextProto(trained.scenario)},
                   {"config_unchanged", ConfigUnchanged(run)}});
    return answer;
  });
}

}  // namespace cgnp
