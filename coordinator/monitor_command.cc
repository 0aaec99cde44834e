#include "monitor_command.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <map>
#include <utility>
#include <thread>

#include <nlohmann/json.hpp>

#include "dds/dds_config.h"
#include "dds/messages.h"
#include "dds/topics.h"
#include "dds/writer_identity.h"
#include "util/json_text.h"

namespace cgnp {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnStop(int) { g_stop = true; }

// One row per run and writer: a record forged under a real run's id by another participant
// gets a row of its own, with its writer shown, rather than overwriting the run's.
struct Row {
  dds::Progress progress;
  std::string writer;   // the writer's participant GUID, first 8 bytes in hex
};
using Rows = std::map<std::pair<std::string, std::uint64_t>, Row>;   // by (run_id, writer handle)

nlohmann::json ToJson(const Row& row) {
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
          {"alive", p.alive}};
}

nlohmann::json ToJson(const Rows& rows) {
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

void PrintTable(const Rows& rows) {
  std::printf("%-28s %-16s %-13s %9s %12s %12s %11s %7s %8s %8s\n", "run", "writer", "phase", "gen", "best", "mean",
              "evaluations", "workers", "dropped", "eta");
  for (const auto& [key, row] : rows) {
    const dds::Progress& p = row.progress;
    std::printf("%-28s %-16s %-13s %4d/%-4d %12.6g %12.6g %11llu %7d %8llu %7.0fs\n", Printable(p.run_id).c_str(),
                row.writer.c_str(), Printable(p.alive ? p.phase : p.phase + "(gone)").c_str(), p.generation,
                p.generations, p.best, p.mean, static_cast<unsigned long long>(p.evaluations_done), p.workers_alive,
                static_cast<unsigned long long>(p.samples_dropped), p.eta_s);
  }
  std::fflush(stdout);
}

}  // namespace

int RunMonitor(const MonitorOptions& options) {
  const std::string config = dds::SelectDdsConfig(options.dds_config);
  if (!options.json) std::fprintf(stderr, "%s\n", config.c_str());
  dds::Entity participant = dds::CreateParticipant(options.domain);
  dds::Entity topic = dds::CreateTopic(participant.get(), dds::TopicKind::kProgress);
  dds::Entity reader = dds::CreateDeepReader(participant.get(), topic.get(), dds::TopicKind::kProgress, 16);
  std::signal(SIGINT, OnStop);
  std::signal(SIGTERM, OnStop);
  Rows runs;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last_new = start;
  while (!g_stop) {
    bool changed = false;
    for (const dds::Progress& p : dds::TakeProgress(reader.get())) {
      if (p.run_id.empty()) continue;
      auto [it, inserted] = runs.try_emplace({p.run_id, p.publication_handle}, Row{p, ""});
      if (inserted) {
        last_new = Clock::now();
        it->second.writer = dds::GuidHex(dds::WriterParticipant(reader.get(), p.publication_handle));
      } else if (p.name.empty()) {
        it->second.progress.alive = p.alive;   // an instance-state change only
      } else {
        it->second.progress = p;
      }
      changed = true;
    }
    const double waited = std::chrono::duration<double>(Clock::now() - start).count();
    if (options.once) {
      const bool settled = !runs.empty() && std::chrono::duration<double>(Clock::now() - last_new).count() > 0.5;
      if (settled || waited > options.timeout_s) break;
    } else if (changed) {
      if (options.json) {
        std::printf("%s", JsonText(ToJson(runs), 0).c_str());
        std::fflush(stdout);
      } else {
        PrintTable(runs);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (options.once) {
    if (options.json) {
      std::printf("%s", JsonText(ToJson(runs)).c_str());
    } else {
      PrintTable(runs);
    }
  }
  return runs.empty() && options.once ? 1 : 0;
}

}  // namespace cgnp
