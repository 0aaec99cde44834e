#ifndef CGNP_COORDINATOR_PROGRESS_READER_H_
#define CGNP_COORDINATOR_PROGRESS_READER_H_

#include <string>
#include <vector>

#include "dds/entity.h"
#include "dds/progress.h"

namespace cgnp {

// A reader of cgnp_progress on `domain`, the topic being durable: a reader created late
// still gets every live run's last record. It keeps 16 samples per instance, so that a
// flood of forged records under a run's id cannot push the real one out before it is taken.
// The DDS config must have been chosen first (dds::SelectDdsConfig). What `monitor` and
// `dashboard` read the runs through.
class ProgressReader {
 public:
  explicit ProgressReader(int domain);

  // The records that arrived since the last call (dds::TakeProgress: malformed samples are
  // dropped there), for a ProgressTable to fold in.
  std::vector<dds::Progress> Take();

  // The GUID (first 8 bytes, hex) of the participant that wrote `record`.
  std::string WriterOf(const dds::Progress& record) const;
  // Its whole GUID (dds::GuidText), "" once that writer is gone: what binds a run's other
  // topics to its coordinator.
  std::string ParticipantOf(const dds::Progress& record) const;

  // The reader's participant, for other readers of the same monitor.
  dds_entity_t participant() const { return participant_.get(); }

 private:
  dds::Entity participant_;
  dds::Entity topic_;
  dds::Entity reader_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_PROGRESS_READER_H_
