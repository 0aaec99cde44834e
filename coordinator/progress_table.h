#ifndef CGNP_COORDINATOR_PROGRESS_TABLE_H_
#define CGNP_COORDINATOR_PROGRESS_TABLE_H_

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>

#include "dds/progress.h"

namespace cgnp {

// One writer's latest record of one run, and who the writer is (its participant's GUID).
struct ProgressRow {
  dds::Progress progress;
  std::string writer;
};

// The runs on a domain as the records taken off cgnp_progress tell them: the rule `monitor`
// and `dashboard` share for folding samples into what they show. Plain C++, tested without
// DDS. Anyone on the domain can publish a record under a real run's id, so the table keeps
// one row per run and writer: a forged record gets a row of its own (the monitor shows it,
// with its writer) and never replaces the record of the writer that spoke for the run first.
class ProgressTable {
 public:
  enum class Change { kNone, kNewRun, kUpdated };
  using Key = std::pair<std::string, std::uint64_t>;   // run id, publication handle

  // Folds in one record. `writer_of` names its writer, and is asked once per new run and
  // writer (a lookup in DDS; a flood of records costs one per row, not one per record). A
  // record without a run id is ignored; one without a name is an instance-state change only
  // (its writer disposed it or is gone), which keeps what is known and updates only `alive`.
  Change Merge(const dds::Progress& record, const std::function<std::string()>& writer_of);

  // Every run and writer.
  const std::map<Key, ProgressRow>& rows() const { return rows_; }
  // Each run by id, as the writer that first published it tells it.
  std::map<std::string, dds::Progress> runs() const;
  // Whether `record` comes from the writer its run is bound to (the first that spoke for it).
  bool FromFirstWriter(const dds::Progress& record) const;

 private:
  std::map<Key, ProgressRow> rows_;
  std::map<std::string, std::uint64_t> first_writer_;   // by run id
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_PROGRESS_TABLE_H_
