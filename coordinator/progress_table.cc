#include "progress_table.h"

namespace cgnp {

ProgressTable::Change ProgressTable::Merge(const dds::Progress& record) {
  if (record.run_id.empty()) return Change::kNone;
  auto [it, inserted] = runs_.try_emplace(record.run_id, record);
  if (inserted) return Change::kNewRun;
  if (record.name.empty()) it->second.alive = record.alive;
  else it->second = record;
  return Change::kUpdated;
}

}  // namespace cgnp
