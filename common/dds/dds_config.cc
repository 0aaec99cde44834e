#include "dds/dds_config.h"

#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include <pugixml.hpp>

#include "util/input_error.h"
#include "util/input_file.h"
#include "util/utf8.h"

namespace cgnp::dds {
namespace {

std::string g_flag_config;   // SelectDdsConfig's --dds-config, absolute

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

void CheckDdsConfigFile(const std::string& path) {
  std::string text;
  try {
    text = ReadInputFile(path, std::size_t{1} << 20);
    CheckUtf8Text(text, path);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (--dds-config)");
  }
  pugi::xml_document document;
  const pugi::xml_parse_result result = document.load_buffer(text.data(), text.size(), pugi::parse_default,
                                                             pugi::encoding_utf8);
  if (!result) {
    std::size_t line = 1, column = 1;
    for (std::ptrdiff_t i = 0; i < result.offset && static_cast<std::size_t>(i) < text.size(); ++i) {
      if (text[static_cast<std::size_t>(i)] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw InputError(path + ":" + std::to_string(line) + ":" + std::to_string(column) +
                     ": --dds-config: not well-formed XML: " + result.description());
  }
  const std::string root = document.document_element().name();
  if (root != "CycloneDDS")
    throw InputError(path + ": --dds-config: the root element is <" + root +
                     ">, not <CycloneDDS>: not a Cyclone DDS config");
}

std::string DdsConfigFromFlag() { return g_flag_config; }

std::string LimitSampleSize(std::size_t bytes) {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  const std::string limit = "<CycloneDDS><Domain id=\"any\"><Internal><MaxSampleSize>" + std::to_string(bytes) +
                            " B</MaxSampleSize></Internal></Domain></CycloneDDS>";
  const std::string current = uri ? uri : "";
  if (current.find(limit) == std::string::npos)   // once per process, however many services
    ::setenv("CYCLONEDDS_URI", (current.empty() ? limit : current + "," + limit).c_str(), 1);
  return "DDS samples larger than " + std::to_string(bytes) + " bytes are dropped (Internal/MaxSampleSize)";
}

std::string SelectDdsConfig(const std::string& flag_path) {
  if (!flag_path.empty()) {
    CheckDdsConfigFile(flag_path);
    g_flag_config = Absolute(flag_path);
    return Use(g_flag_config, "--dds-config");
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
