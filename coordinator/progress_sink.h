#ifndef CGNP_COORDINATOR_PROGRESS_SINK_H_
#define CGNP_COORDINATOR_PROGRESS_SINK_H_

#include "dds/progress.h"

namespace cgnp {

// Receives every progress record of a run (dds/progress.h): a terminal bar, log lines, the
// DDS progress topic.
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual void Report(const dds::Progress& progress) = 0;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_PROGRESS_SINK_H_
