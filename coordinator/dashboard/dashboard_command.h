#ifndef CGNP_COORDINATOR_DASHBOARD_DASHBOARD_COMMAND_H_
#define CGNP_COORDINATOR_DASHBOARD_DASHBOARD_COMMAND_H_

#include <string>

#include "dashboard/listen_address.h"

namespace cgnp {

struct DashboardOptions {
  std::string runs;                      // a folder of run folders; "" for live runs only
  std::string listen = kDefaultListen;
  std::string token;
  int domain = 0;
  std::string dds_config;
  bool allow_eval = false;               // POST /api/evaluate (one_off_evaluation.h) answers
};

// `cgnp-coordinator dashboard`: serves the web view of the runs in --runs and of the live
// runs on the DDS domain (a DDS monitor like `monitor`, through the same ProgressReader),
// printing its URL on stdout, until SIGINT or SIGTERM. With allow_eval, the run page's "Try
// a change" evaluates edited networks in this process (one at a time). Throws InputError for bad flags: an
// address that is not one, a non-loopback one without --token, a --runs that is not a folder.
int RunDashboard(const DashboardOptions& options);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_DASHBOARD_COMMAND_H_
