#include "run_outputs/seeds_file.h"

#include <nlohmann/json.hpp>

#include "run_outputs/summary.h"
#include "util/input_error.h"
#include "util/json_text.h"
#include "util/text_file.h"

namespace cgnp {

bool SeedRun::done() const { return status == kStatusDone; }

std::string SeedDirName(std::uint64_t seed) { return "seed_" + std::to_string(seed); }

std::uint64_t ChooseSeed(const std::vector<SeedRun>& seeds) {
  const SeedRun* best = &seeds.front();
  for (const SeedRun& s : seeds)
    if (s.best_fitness > best->best_fitness || (s.best_fitness == best->best_fitness && s.seed < best->seed))
      best = &s;
  return best->seed;
}

const std::vector<std::string>& ChosenRunFiles() {
  static const std::vector<std::string> files = {"best.textproto", "summary.json", "generations.csv",
                                                 "gen0_best.textproto", "ga_best.textproto"};
  return files;
}

void WriteSeeds(const std::string& path, const SeedsRecord& record) {
  nlohmann::json seeds = nlohmann::json::array();
  for (const SeedRun& s : record.seeds)
    seeds.push_back({{"seed", s.seed}, {"dir", s.dir}, {"status", s.status}, {"best_fitness", s.best_fitness},
                     {"ga_best_fitness", s.ga_best_fitness}});
  nlohmann::json j = {{"schema_version", record.schema_version}, {"seeds", seeds}, {"chosen_by", record.chosen_by}};
  if (record.chosen_seed) j["chosen_seed"] = *record.chosen_seed;
  WriteFileAtomically(path, JsonText(j) + "\n");
}

SeedsRecord ReadSeeds(const std::string& path) {
  const std::string text = ReadFile(path);
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(path + ": not a JSON object");
  try {
    SeedsRecord r;
    r.schema_version = j.at("schema_version").get<int>();
    if (r.schema_version > kSeedsSchemaVersion)
      throw InputError(path + ": schema_version " + std::to_string(r.schema_version) + " is newer than this build's " +
                       std::to_string(kSeedsSchemaVersion));
    for (const nlohmann::json& s : j.at("seeds"))
      r.seeds.push_back({s.at("seed").get<std::uint64_t>(), s.at("dir").get<std::string>(),
                         s.at("status").get<std::string>(), s.at("best_fitness").get<double>(),
                         s.at("ga_best_fitness").get<double>()});
    if (j.contains("chosen_seed")) r.chosen_seed = j.at("chosen_seed").get<std::uint64_t>();
    r.chosen_by = j.value("chosen_by", r.chosen_by);
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace cgnp
