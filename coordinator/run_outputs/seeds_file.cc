#include "run_outputs/seeds_file.h"

#include <nlohmann/json.hpp>

#include "run_outputs/summary.h"
#include "util/input_error.h"
#include "util/text_file.h"

namespace cgnp {

bool SeedRun::done() const { return status == kStatusDone; }

SeedsFile ReadSeedsFile(const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ReadFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("seeds") || !j.at("seeds").is_array())
    throw InputError(path + ": no \"seeds\" list");
  SeedsFile file;
  file.schema_version = j.value("schema_version", 0);
  if (file.schema_version > kSeedsSchemaVersion)
    throw InputError(path + ": schema_version " + std::to_string(file.schema_version) + " is newer than this build's " +
                     std::to_string(kSeedsSchemaVersion));
  try {
    for (const nlohmann::json& s : j.at("seeds")) {
      SeedRun run;
      run.seed = s.at("seed").get<std::uint64_t>();
      run.dir = s.at("dir").get<std::string>();
      run.status = s.value("status", std::string());
      run.best_fitness = s.value("best_fitness", 0.0);
      run.ga_best_fitness = s.value("ga_best_fitness", 0.0);
      file.seeds.push_back(run);
    }
    if (j.contains("chosen_seed") && !j.at("chosen_seed").is_null()) file.chosen_seed = j.at("chosen_seed").get<std::uint64_t>();
    file.chosen_by = j.value("chosen_by", std::string());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": " + e.what());
  }
  return file;
}

}  // namespace cgnp
