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

// One row per run and writer (ProgressTable): a record forged under a real run's id by
// another participant shows as a row of its own, with its writer.
nlohmann::json ToJson(const ProgressRow& row) {
  const dds::Progress& p = row.progress;
  return {{"run_id", p.run_id},
          {"writer", row.writer},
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
          {"samples_dropped", p.samples_dropped},
          {"worker_samples_dropped", p.worker_samples_dropped},
          {"alive", p.alive}};
}

nlohmann::json ToJson(const std::map<ProgressTable::Key, ProgressRow>& rows) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [key, row] : rows) list.push_back(ToJson(row));
  return list;
}

// `text` with every byte outside printable ASCII as '?': strings off the wire may hold
// anything, terminal escapes included.
std::string Printable(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (c < 0x20 || c > 0x7e) c = '?';
  return out;
}

void PrintTable(const std::map<ProgressTable::Key, ProgressRow>& rows) {
  std::printf("%-28s %-16s %-13s %9s %12s %12s %11s %7s %8s %8s %8s\n", "run", "writer", "phase", "gen", "best",
              "mean", "evaluations", "workers", "dropped", "w.drop", "eta");
  for (const auto& [key, row] : rows) {
    const dds::Progress& p = row.progress;
    std::printf("%-28s %-16s %-13s %4d/%-4d %12.6g %12.6g %11llu %7d %8llu %8llu %7.0fs\n", Printable(p.run_id).c_str(),
                row.writer.c_str(), Printable(p.alive ? p.phase : p.phase + "(gone)").c_str(), p.generation,
                p.generations, p.best, p.mean, static_cast<unsigned long long>(p.evaluations_done), p.workers_alive,
                static_cast<unsigned long long>(p.samples_dropped),
                static_cast<unsigned long long>(p.worker_samples_dropped), p.eta_s);
  }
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
      const ProgressTable::Change change = table.Merge(p, [&] { return reader.WriterOf(p); });
      if (change == ProgressTable::Change::kNewRun) last_new = Clock::now();
      changed = changed || change != ProgressTable::Change::kNone;
    }
    const double waited = std::chrono::duration<double>(Clock::now() - start).count();
    if (options.once) {
      const bool settled =
          !table.rows().empty() && std::chrono::duration<double>(Clock::now() - last_new).count() > 0.5;
      if (settled || waited > options.timeout_s) break;
    } else if (changed) {
      if (options.json) {
        std::printf("%s", JsonText(ToJson(table.rows()), 0).c_str());
        std::fflush(stdout);
      } else {
        PrintTable(table.rows());
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (options.once) {
    if (options.json) std::printf("%s", JsonText(ToJson(table.rows())).c_str());
    else PrintTable(table.rows());
  }
  return table.rows().empty() && options.once ? 1 : 0;
}

}  // namespace cgnp
