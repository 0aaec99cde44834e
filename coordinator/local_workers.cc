#include "local_workers.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include <spdlog/spdlog.h>

#include "util/input_error.h"
#include "util/thread_pool.h"

extern char** environ;

namespace cgnp {

std::string LocalWorkers::DefaultBinary() {
  char buffer[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) return "cgnp-worker";
  buffer[n] = '\0';
  return (std::filesystem::path(buffer).parent_path() / "cgnp-worker").string();
}

LocalWorkers::LocalWorkers(const std::string& binary, int count, int domain, const std::string& dds_config) {
  if (!std::filesystem::exists(binary)) throw InputError(binary + ": --local-workers: no worker binary there");
  const int threads = std::max(1, UsableCores() / std::max(1, count));
  for (int i = 0; i < count; ++i) {
    std::vector<std::string> args = {binary, "serve", "--threads", std::to_string(threads), "--domain",
                                     std::to_string(domain)};
    if (!dds_config.empty()) args.insert(args.end(), {"--dds-config", dds_config});
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, pids_.empty() ? 0 : pids_.front());
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, binary.c_str(), nullptr, &attr, argv.data(), environ);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) throw std::runtime_error("starting " + binary + ": " + std::strerror(rc));
    pids_.push_back(pid);
  }
  spdlog::info("started {} local workers ({} threads each)", count, threads);
}

LocalWorkers::~LocalWorkers() {
  for (pid_t pid : pids_) ::kill(pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (pid_t pid : pids_) {
    for (;;) {
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) != 0) break;
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
}

}  // namespace cgnp
