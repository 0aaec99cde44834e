#include "dashboard/dashboard_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <thread>

#include "dashboard/domain_readers.h"
#include "dashboard/http_server.h"
#include "dashboard/live_runs.h"
#include "dashboard/routes.h"
#include "dashboard/run_folders.h"
#include "dds/dds_config.h"
#include "progress_reader.h"
#include "stop_signal.h"
#include "util/input_error.h"

namespace cgnp {
namespace {

void CheckRunsFolder(const std::string& runs) {
  std::error_code error;
  if (!runs.empty() && !std::filesystem::is_directory(runs, error))
    throw InputError(runs + ": --runs is not a folder");
}

std::string Url(const ListenAddress& address, int port, const std::string& token) {
  const bool v6 = address.host.find(':') != std::string::npos;
  const std::string host = v6 ? "[" + address.host + "]" : address.host;
  return "http://" + host + ":" + std::to_string(port) + "/" + (token.empty() ? "" : "?token=" + token);
}

}  // namespace

int RunDashboard(const DashboardOptions& options) {
  const ListenAddress address = ParseListenAddress(options.listen);
  CheckToken(address, options.token);
  CheckRunsFolder(options.runs);
  std::fprintf(stderr, "%s\n", dds::SelectDdsConfig(options.dds_config).c_str());
  ProgressReader reader(options.domain);
  DomainReaders domain(reader.participant());
  LiveRuns live;
  std::optional<RunFolders> folders;
  if (!options.runs.empty()) folders.emplace(options.runs);
  const std::function<DashboardView()> view = [&] {
    return live.View(folders ? folders->Scan() : std::vector<FolderRun>{});
  };
  OneOffEvaluations one_off;
  OneOffEvaluations* const allowed = options.allow_eval ? &one_off : nullptr;
  HttpServer server(address, options.token, [&](const HttpRequest& request) {
    return AnswerDashboard(request, view, options.token, allowed);
  });
  const int port = server.Bind();
  std::printf("cgnp-coordinator dashboard: %s\n", Url(address, port, options.token).c_str());
  if (options.allow_eval)
    std::fprintf(stderr, "--allow-eval: the run page evaluates edited networks in this process, on this host\n");
  std::fflush(stdout);
  CatchStopSignals();
  std::thread serving([&] { server.Serve(); });
  // The curves come from cgnp_generation, which keeps every generation, so nothing is lost
  // between folds; 100 ms keeps the page's view fresh and costs next to nothing when idle.
  while (!StopRequested()) {
    live.Fold(reader, domain);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  server.Stop();
  serving.join();
  return 0;
}

}  // namespace cgnp
