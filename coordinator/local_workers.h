#ifndef CGNP_COORDINATOR_LOCAL_WORKERS_H_
#define CGNP_COORDINATOR_LOCAL_WORKERS_H_

#include <sys/types.h>

#include <string>
#include <vector>

namespace cgnp {

// Worker processes on this machine for --local-workers: `count` cgnp-worker serve
// processes on `domain`, sharing this machine's usable cores, in their own process group.
// Stopped with SIGTERM (then SIGKILL) when this object goes.
class LocalWorkers {
 public:
  LocalWorkers(const std::string& worker_binary, int count, int domain, const std::string& dds_config);
  ~LocalWorkers();
  LocalWorkers(const LocalWorkers&) = delete;
  LocalWorkers& operator=(const LocalWorkers&) = delete;

  // The binary --local-workers uses by default: cgnp-worker beside this executable.
  static std::string DefaultBinary();

 private:
  std::vector<pid_t> pids_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_LOCAL_WORKERS_H_
