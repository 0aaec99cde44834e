#ifndef CGNP_COORDINATOR_CONSOLE_PROGRESS_H_
#define CGNP_COORDINATOR_CONSOLE_PROGRESS_H_

#include "progress_sink.h"

namespace cgnp {

// Progress for a person: on a terminal one bar that redraws itself, with the ETA; off a
// terminal (logs, CI) one line per generation or round.
class ConsoleProgress : public ProgressSink {
 public:
  ConsoleProgress();
  void Report(const dds::Progress& progress) override;

 private:
  bool terminal_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_CONSOLE_PROGRESS_H_
