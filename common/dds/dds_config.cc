#include "dds/dds_config.h"

#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "util/input_error.h"

namespace cgnp::dds {
namespace {

std::string ExecutableDir() {
  char buffer[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) return ".";
  buffer[n] = '\0';
  return std::filesystem::path(buffer).parent_path().string();
}

std::string Absolute(const std::string& path) { return std::filesystem::absolute(path).lexically_normal().string(); }

std::string Use(const std::string& path, const std::string& why) {
  ::setenv("CYCLONEDDS_URI", ("file://" + path).c_str(), 1);
  return "DDS config: " + path + " (" + why + ")";
}

}  // namespace

std::string SelectDdsConfig(const std::string& flag_path) {
  if (!flag_path.empty()) {
    if (!std::filesystem::is_regular_file(flag_path))
      throw InputError(flag_path + ": --dds-config: no such file");
    return Use(Absolute(flag_path), "--dds-config");
  }
  if (const char* uri = std::getenv("CYCLONEDDS_URI"); uri && *uri)
    return std::string("DDS config: ") + uri + " (CYCLONEDDS_URI)";
  std::vector<std::string> candidates;
  if (const char* dir = std::getenv("CGNP_CONFIG_DIR"); dir && *dir)
    candidates.push_back(std::string(dir) + "/dds/loopback.xml");
  const std::string exe = ExecutableDir();
  candidates.push_back(exe + "/../../configs/dds/loopback.xml");
  candidates.push_back(exe + "/../share/cgnp/dds/loopback.xml");
  candidates.push_back("/usr/share/cgnp/dds/loopback.xml");
  for (const std::string& candidate : candidates)
    if (std::filesystem::is_regular_file(candidate)) return Use(Absolute(candidate), "loopback default");
  throw InputError("no DDS config: give --dds-config or CYCLONEDDS_URI (the loopback default "
                   "configs/dds/loopback.xml was not found near " + exe + ")");
}

}  // namespace cgnp::dds
