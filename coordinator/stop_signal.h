#ifndef CGNP_COORDINATOR_STOP_SIGNAL_H_
#define CGNP_COORDINATOR_STOP_SIGNAL_H_

namespace cgnp {

// For the commands that run until they are stopped (monitor, dashboard): after
// CatchStopSignals, SIGINT and SIGTERM only make StopRequested true, so that the command
// ends its loop and cleans up (DDS entities deleted, sockets closed).
void CatchStopSignals();
bool StopRequested();

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_STOP_SIGNAL_H_
