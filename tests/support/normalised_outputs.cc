#include "normalised_outputs.h"

#include <sstream>

namespace cgnp::testing {

std::string GenerationsWithoutSeconds(const std::string& csv) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

nlohmann::json SummaryWithoutTimings(nlohmann::json summary) {
  for (const char* key : {"wall_seconds", "workers_seen", "dispatch"}) summary.erase(key);
  return summary;
}

}  // namespace cgnp::testing
