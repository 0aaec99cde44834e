#include "dashboard/worker_table.h"

#include "cgnp.h"
#include "util/build_info.h"

namespace cgnp {

WorkerTable::WorkerTable() : registry_(kBuildFingerprint, cgnp_WIRE_PROTOCOL_VERSION) {}

void WorkerTable::Observe(const dds::WorkerStatusMsg& status, const std::function<std::string()>& participant_of,
                          const WorkerRegistry::WriterAlive& writer_alive, Clock::time_point now) {
  const WorkerRegistry::Change change = registry_.Observe(status, participant_of, writer_alive);
  if (change.impostor || change.refused || !status.alive) return;
  NoteHeard(status, now);
}

void WorkerTable::NoteHeard(const dds::WorkerStatusMsg& status, Clock::time_point now) {
  if (registry_.Find(status.worker_id) == nullptr) return;
  if (heard_.size() > registry_.size())   // the registry forgot some ids to make room
    std::erase_if(heard_, [&](const auto& entry) { return registry_.Find(entry.first) == nullptr; });
  auto [it, inserted] = heard_.try_emplace(status.worker_id, LastHeard{now, now, status.tasks_done, 0});
  LastHeard& h = it->second;
  h.last = now;
  if (inserted) return;
  if (status.tasks_done < h.done_since) {   // restarted under its id
    h = {now, now, status.tasks_done, 0};
    return;
  }
  const double window = std::chrono::duration<double>(now - h.since).count();
  if (window < std::chrono::duration<double>(kRateWindow).count()) return;
  h.rate = static_cast<double>(status.tasks_done - h.done_since) / window;
  h.since = now;
  h.done_since = status.tasks_done;
}

void WorkerTable::Expire(const WorkerRegistry::WriterAlive& writer_alive) { registry_.Expire(writer_alive); }

std::vector<WorkerRow> WorkerTable::Rows(Clock::time_point now) const {
  std::vector<WorkerRow> rows;
  for (const auto& [id, w] : registry_.workers()) {
    const dds::WorkerStatusMsg& s = w.status;
    WorkerRow row{.id = id, .host = s.host, .pid = s.pid, .threads = s.threads, .capacity = s.capacity,
                  .in_hand = s.in_hand, .tasks_done = s.tasks_done, .alive = w.alive, .usable = w.usable,
                  .samples_dropped = s.samples_dropped};
    if (const auto h = heard_.find(id); h != heard_.end()) {
      row.tasks_per_s = w.alive ? h->second.rate : 0;
      row.last_seen_s = std::chrono::duration<double>(now - h->second.last).count();
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace cgnp
