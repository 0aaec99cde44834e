#include "dashboard/dashboard_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "dashboard/http_server.h"
#include "dashboard/live_history.h"
#include "dashboard/routes.h"
#include "dashboard/run_folders.h"
#include "dds/dds_config.h"
#include "progress_reader.h"
#include "progress_table.h"
#include "stop_signal.h"
#include "util/input_error.h"

namespace cgnp {
namespace {

// The live runs, folded in by the DDS thread and read by the HTTP threads.
class LiveRuns {
 public:
  // The curve takes only the records of each run's first writer: a forged record under a
  // run's id gets a row of its own in the table and no point on the run's curve.
  void Fold(const std::vector<dds::Progress>& records, const ProgressReader& reader) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const dds::Progress& p : records) {
      table_.Merge(p, [&] { return reader.WriterOf(p); });
      if (table_.FromFirstWriter(p)) history_.Add(p);
    }
  }

  // The runs as they are now (a copy of the table; the history locks itself).
  DashboardView View(std::vector<FolderRun> folders) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return {std::move(folders), table_.runs(), &history_};
  }

 private:
  mutable std::mutex mutex_;
  ProgressTable table_;
  LiveHistory history_;
};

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
  LiveRuns live;
  std::optional<RunFolders> folders;
  if (!options.runs.empty()) folders.emplace(options.runs);
  const std::function<DashboardView()> view = [&] {
    return live.View(folders ? folders->Scan() : std::vector<FolderRun>{});
  };
  HttpServer server(address, options.token,
                    [&](const HttpRequest& request) { return AnswerDashboard(request, view, options.token); });
  const int port = server.Bind();
  std::printf("cgnp-coordinator dashboard: %s\n", Url(address, port, options.token).c_str());
  std::fflush(stdout);
  CatchStopSignals();
  std::thread serving([&] { server.Serve(); });
  // Often: cgnp_progress keeps one record per run (KEEP_LAST 1), so a record not taken
  // before the run's next one is lost to the curve; an empty take costs next to nothing.
  while (!StopRequested()) {
    live.Fold(reader.Take(), reader);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  server.Stop();
  serving.join();
  return 0;
}

}  // namespace cgnp
