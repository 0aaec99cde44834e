#include "progress_table.h"

namespace cgnp {

ProgressTable::Change ProgressTable::Merge(const dds::Progress& record,
                                           const std::function<std::string()>& writer_of) {
  if (record.run_id.empty()) return Change::kNone;
  first_writer_.try_emplace(record.run_id, record.publication_handle);
  auto [it, inserted] = rows_.try_emplace(Key{record.run_id, record.publication_handle}, ProgressRow{record, ""});
  if (inserted) {
    it->second.writer = writer_of();
    return Change::kNewRun;
  }
  if (record.name.empty()) it->second.progress.alive = record.alive;
  else it->second.progress = record;
  return Change::kUpdated;
}

std::map<std::string, dds::Progress> ProgressTable::runs() const {
  std::map<std::string, dds::Progress> runs;
  for (const auto& [run_id, handle] : first_writer_) runs.emplace(run_id, rows_.at(Key{run_id, handle}).progress);
  return runs;
}

bool ProgressTable::FromFirstWriter(const dds::Progress& record) const {
  const auto it = first_writer_.find(record.run_id);
  return it != first_writer_.end() && it->second == record.publication_handle;
}

}  // namespace cgnp
