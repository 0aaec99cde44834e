#ifndef CGNP_COORDINATOR_LOCAL_WORKERS_H_
#define CGNP_COORDINATOR_LOCAL_WORKERS_H_

#include <string>
#include <vector>

#include "util/child_process.h"

namespace cgnp {

// Worker processes on this machine for --local-workers: `count` cgnp-worker serve
// processes on `domain`, sharing this machine's usable cores, each in a process group of its
// own (a Ctrl-C at the terminal reaches the coordinator, which stops them). Stopped with
// SIGTERM, then SIGKILL after 5 s, when this object goes; a worker that cannot be started
// is an error, and the ones already started are killed.
class LocalWorkers {
 public:
  LocalWorkers(const std::string& worker_binary, int count, int domain, const std::string& dds_config);
  ~LocalWorkers();
  LocalWorkers(const LocalWorkers&) = delete;
  LocalWorkers& operator=(const LocalWorkers&) = delete;

  // The binary --local-workers uses by default: cgnp-worker beside this executable.
  static std::string DefaultBinary();
  // Throws InputError ("PATH: --local-workers: ...") unless `binary` is an executable
  // regular file.
  static void CheckBinary(const std::string& binary);

 private:
  // SIGTERM to every worker started, then SIGKILL to those still there after 5 s.
  void StopAll();

  std::vector<ChildProcess> workers_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_LOCAL_WORKERS_H_
