#include "monitor_command.h"

#include <chrono>
#include <cstdio>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

#include "dds/dds_config.h"
#include "progress_reader.h"
#include "progress_table.h"
#include "stop_signal.h"
#include "util/json_text.h"

namespace cgnp {
namespace {

nlohmann::json ToJson(const dds::Progress& p) {
  return {{"run_id", p.run_id},
          {"name", p.name},
          {"phase", p.phase},
          {"generation", p.generation},
          {"generations", p.generations},
          {"best", p.best},
          {"mean", p.mean},
          {"evaluations_done", p.evaluations_done},
          {"evaluations_total", p.evaluations_total},
          {"workers_alive", p.workers_alive},
          {"elapsed_s", p.elapsed_s},
          {"eta_s", p.eta_s},
          {"message", p.message},
          {"alive", p.alive}};
}

void PrintTable(const std::map<std::string, dds::Progress>& runs) {
  std::printf("%-28s %-13s %9s %12s %12s %11s %7s %8s\n", "run", "phase", "gen", "best", "mean", "evaluations",
              "workers", "eta");
  for (const auto& [id, p] : runs)
    std::printf("%-28s %-13s %4d/%-4d %12.6g %12.6g %11llu %7d %7.0fs\n", id.c_str(),
                (p.alive ? p.phase : p.phase + "(gone)").c_str(), p.generation, p.generations, p.best, p.mean,
                static_cast<unsigned long long>(p.evaluations_done), p.workers_alive, p.eta_s);
  std::fflush(stdout);
}

void PrintJson(const std::map<std::string, dds::Progress>& runs, int indent) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [id, p] : runs) list.push_back(ToJson(p));
  std::printf("%s", JsonText(list, indent).c_str());
  std::fflush(stdout);
}

}  // namespace

int RunMonitor(const MonitorOptions& options) {
  const std::string config = dds::SelectDdsConfig(options.dds_config);
  if (!options.json) std::fprintf(stderr, "%s\n", config.c_str());
  ProgressReader reader(options.domain);
  CatchStopSignals();
  ProgressTable table;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last_new = start;
  while (!StopRequested()) {
    bool changed = false;
    for (const dds::Progress& p : reader.Take()) {
      const ProgressTable::Change change = table.Merge(p);
      if (change == ProgressTable::Change::kNewRun) last_new = Clock::now();
      changed = changed || change != ProgressTable::Change::kNone;
    }
    const double waited = std::chrono::duration<double>(Clock::now() - start).count();
    if (options.once) {
      const bool settled =
          !table.runs().empty() && std::chrono::duration<double>(Clock::now() - last_new).count() > 0.5;
      if (settled || waited > options.timeout_s) break;
    } else if (changed) {
      if (options.json) PrintJson(table.runs(), 0);
      else PrintTable(table.runs());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (options.once) {
    if (options.json) PrintJson(table.runs(), 2);
    else PrintTable(table.runs());
  }
  return table.runs().empty() && options.once ? 1 : 0;
}

}  // namespace cgnp
