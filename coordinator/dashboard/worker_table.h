#ifndef CGNP_COORDINATOR_DASHBOARD_WORKER_TABLE_H_
#define CGNP_COORDINATOR_DASHBOARD_WORKER_TABLE_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "dds/messages.h"
#include "worker_registry.h"

namespace cgnp {

// A worker as the dashboard's table shows it.
struct WorkerRow {
  std::string id, host;
  int pid = 0, threads = 0, capacity = 0, in_hand = 0;
  std::uint64_t tasks_done = 0;
  double tasks_per_s = 0;      // between its statuses at least kRateWindow apart; 0 until then
  bool alive = false;          // its status writer is there (lost on dispose or lease end)
  bool usable = false;         // this build's fingerprint and protocol, and a capacity
  double last_seen_s = 0;      // since its last status
  std::uint64_t samples_dropped = 0;

  bool operator==(const WorkerRow&) const = default;
};

// The workers on the domain, folded from cgnp_worker_status by the rules the coordinator
// uses (WorkerRegistry: a worker id is told by the status writer that first advertised it
// while that writer lives; impostors change nothing; a worker goes when it disposes its
// status or its writer's lease ends; the known ids are bounded), plus what only a view
// needs: when each was last heard of and its rate. Quarantine is the coordinator's own
// judgement and on no topic, so the table does not know it. Not thread-safe: the caller
// locks.
class WorkerTable {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::seconds kRateWindow{2};

  WorkerTable();

  void Observe(const dds::WorkerStatusMsg& status, const std::function<std::string()>& participant_of,
               const WorkerRegistry::WriterAlive& writer_alive, Clock::time_point now);
  // The workers whose writer's lease ended while their status instance stayed registered.
  void Expire(const WorkerRegistry::WriterAlive& writer_alive);

  // Every worker known, by id, as of `now`.
  std::vector<WorkerRow> Rows(Clock::time_point now) const;

 private:
  struct LastHeard {
    Clock::time_point last;
    Clock::time_point since;          // the start of the rate's window
    std::uint64_t done_since = 0;     // tasks_done then
    double rate = 0;
  };

  void NoteHeard(const dds::WorkerStatusMsg& status, Clock::time_point now);

  WorkerRegistry registry_;
  std::map<std::string, LastHeard> heard_;   // by worker id, those the registry knows
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_WORKER_TABLE_H_
