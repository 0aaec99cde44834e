#ifndef CGNP_COORDINATOR_MONITOR_COMMAND_H_
#define CGNP_COORDINATOR_MONITOR_COMMAND_H_

#include <string>

namespace cgnp {

struct MonitorOptions {
  bool once = false;
  bool json = false;
  double timeout_s = 5;
  int domain = 0;
  std::string dds_config;
};

// `cgnp-coordinator monitor`: lists every run on the domain from the durable progress
// topic (runs started before the monitor included) and follows them live, or with --once
// prints what it sees within --timeout and exits (0 when it saw a run, 1 when none).
int RunMonitor(const MonitorOptions& options);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_MONITOR_COMMAND_H_
