#include "local_workers.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <spdlog/spdlog.h>

#include "util/input_error.h"
#include "util/thread_pool.h"

namespace cgnp {

std::string LocalWorkers::DefaultBinary() {
  char buffer[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) return "cgnp-worker";
  buffer[n] = '\0';
  return (std::filesystem::path(buffer).parent_path() / "cgnp-worker").string();
}

void LocalWorkers::CheckBinary(const std::string& binary) {
  std::error_code error;
  if (!std::filesystem::exists(binary, error)) throw InputError(binary + ": --local-workers: no worker binary there");
  if (!std::filesystem::is_regular_file(binary, error) || ::access(binary.c_str(), X_OK) != 0)
    throw InputError(binary + ": --local-workers: not an executable file");
}

LocalWorkers::LocalWorkers(const std::string& binary, int count, int domain, const std::string& dds_config) {
  CheckBinary(binary);
  const int threads = std::max(1, UsableCores() / std::max(1, count));
  for (int i = 0; i < count; ++i) {
    std::vector<std::string> args = {binary, "serve", "--threads", std::to_string(threads), "--domain",
                                     std::to_string(domain)};
    if (!dds_config.empty()) args.insert(args.end(), {"--dds-config", dds_config});
    try {
      workers_.emplace_back(args, ChildOptions{.process_group = 0});
    } catch (const std::system_error& e) {
      StopAll();   // the destructor does not run for a constructor that throws
      throw std::runtime_error(std::string(e.what()) + " (local worker " + std::to_string(i + 1) + " of " +
                               std::to_string(count) + ")");
    }
  }
  spdlog::info("started {} local workers ({} threads each)", count, threads);
}

LocalWorkers::~LocalWorkers() { StopAll(); }

void LocalWorkers::StopAll() {
  for (ChildProcess& worker : workers_) worker.Signal(SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (ChildProcess& worker : workers_) worker.Stop(deadline);
  workers_.clear();
}

}  // namespace cgnp
