#include "dashboard/live_runs.h"

#include <algorithm>

namespace cgnp {

void LiveRuns::Fold(ProgressReader& progress, DomainReaders& domain) {
  FoldProgress(progress);
  FoldGenerations(domain);
  FoldStatuses(domain);
}

// A run's first writer, once it is seen with data, binds the run's curve to its participant:
// a forged record under the run's id gets a row of its own in the table and its writer's
// generations never reach the run's curve.
void LiveRuns::FoldProgress(ProgressReader& reader) {
  const std::vector<dds::Progress> records = reader.Take();
  std::lock_guard<std::mutex> lock(mutex_);
  for (const dds::Progress& p : records) {
    table_.Merge(p, [&] { return reader.WriterOf(p); });
    if (!p.name.empty() && table_.FromFirstWriter(p) && !history_.Bound(p.run_id))
      history_.Bind(p.run_id, reader.ParticipantOf(p));
  }
}

// A take returns its samples instance by instance, not in the order they were written: the
// instance of a generation another writer made first (a forger writing high generations
// first) comes before an older one's, which LiveHistory would then drop as out of order. A
// run's writer writes its generations in order, so sorting by generation restores it.
void LiveRuns::FoldGenerations(DomainReaders& domain) {
  std::vector<dds::GenerationMsg> samples = domain.TakeGenerations();
  std::stable_sort(samples.begin(), samples.end(),
                   [](const dds::GenerationMsg& a, const dds::GenerationMsg& b) { return a.generation < b.generation; });
  for (const dds::GenerationMsg& g : samples) history_.Add(domain.GenerationParticipant(g), g);
}

void LiveRuns::FoldStatuses(DomainReaders& domain) {
  const std::vector<dds::WorkerStatusMsg> statuses = domain.TakeStatuses();
  const auto alive = [&](dds_instance_handle_t h) { return domain.StatusWriterAlive(h); };
  const auto now = WorkerTable::Clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  for (const dds::WorkerStatusMsg& s : statuses)
    workers_.Observe(s, [&] { return domain.StatusParticipant(s); }, alive, now);
  if (now < next_expiry_check_) return;   // a lookup per worker: not at every fold
  next_expiry_check_ = now + std::chrono::seconds(1);
  workers_.Expire(alive);
}

DashboardView LiveRuns::View(std::vector<FolderRun> folders) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {std::move(folders), table_.runs(), &history_, workers_.Rows(WorkerTable::Clock::now())};
}

}  // namespace cgnp
