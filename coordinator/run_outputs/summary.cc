#include "run_outputs/summary.h"

#include "util/input_error.h"
#include "util/json_text.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

using nlohmann::json;

// The keys of a finished run and those of one that did not finish, as they were before
// the schema had a version: reports and scripts read them.
json Encode(const RunSummary& s) {
  json j = {
      {"schema_version", s.schema_version},
      {"name", s.name},
      {"config_path", s.config_path},
      {"config_content_hash", s.config_content_hash},
      {"status", s.status},
      {"hc_rounds", s.hc_rounds},
      {"evaluations", s.evaluations},
      {"evaluations_by_phase", {{"ga", s.ga_evaluations}, {"hill_climbing", s.hc_evaluations}}},
      {"hc_evaluations_by_climber", s.climber_evaluations},
      {"hc_climbers", ClimbersToJson(s.climbers)},
      {"wall_seconds", s.wall_seconds},
      {"workers_seen", s.workers_seen},
      {"dispatch", s.dispatch},
  };
  if (s.preset) j["preset"] = *s.preset;
  if (s.confirmation_evaluations > 0) j["evaluations_by_phase"]["hc_confirmation"] = s.confirmation_evaluations;
  if (s.optimizer) j["optimizer"] = *s.optimizer;
  if (s.done()) {
    j["best_fitness"] = s.best_fitness;
    j["ga_best_fitness"] = s.ga_best_fitness;
    j["hc_best_fitness"] = s.hc_best_fitness;
    j["hc_local_max_reached"] = s.hc_local_max_reached;
    j["best_metrics"] = s.best_metrics;
    if (s.template_fitness) j["template_fitness"] = *s.template_fitness;
  } else {
    j["message"] = s.message;
    j["generation"] = s.generation;
  }
  return j;
}

// Reads `key` into `out` when it is there; a value of another type is an error.
template <typename T>
void Take(const json& j, const char* key, T& out, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return;
  try {
    out = it->get<T>();
  } catch (const json::exception& e) {
    throw InputError(where + ": \"" + key + "\" is " + it->type_name() + ": " + e.what());
  }
}

template <typename T>
void Take(const json& j, const char* key, std::optional<T>& out, const std::string& where) {
  if (!j.contains(key) || j.at(key).is_null()) return;
  T value{};
  Take(j, key, value, where);
  out = value;
}

}  // namespace

void WriteSummary(const std::string& path, const RunSummary& summary) {
  WriteFileAtomically(path, JsonText(Encode(summary)));
}

RunSummary ParseSummary(const std::string& text, const std::string& where) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(where + ": not JSON: " + e.what());
  }
  if (!j.is_object()) throw InputError(where + ": not a JSON object");
  RunSummary s;
  s.schema_version = 0;   // a summary without one predates the schema
  Take(j, "schema_version", s.schema_version, where);
  if (s.schema_version > kSummarySchemaVersion)
    throw InputError(where + ": schema_version " + std::to_string(s.schema_version) + " is newer than this program's " +
                     std::to_string(kSummarySchemaVersion) + "; use the coordinator that wrote it");
  Take(j, "name", s.name, where);
  Take(j, "preset", s.preset, where);
  Take(j, "optimizer", s.optimizer, where);
  Take(j, "config_path", s.config_path, where);
  Take(j, "config_content_hash", s.config_content_hash, where);
  Take(j, "status", s.status, where);
  Take(j, "best_fitness", s.best_fitness, where);
  Take(j, "ga_best_fitness", s.ga_best_fitness, where);
  Take(j, "hc_best_fitness", s.hc_best_fitness, where);
  Take(j, "hc_local_max_reached", s.hc_local_max_reached, where);
  Take(j, "best_metrics", s.best_metrics, where);
  Take(j, "template_fitness", s.template_fitness, where);
  Take(j, "message", s.message, where);
  Take(j, "generation", s.generation, where);
  Take(j, "hc_rounds", s.hc_rounds, where);
  Take(j, "evaluations", s.evaluations, where);
  if (const auto phases = j.find("evaluations_by_phase"); phases != j.end() && !phases->is_null()) {
    if (!phases->is_object()) throw InputError(where + ": \"evaluations_by_phase\" is " + phases->type_name());
    Take(*phases, "ga", s.ga_evaluations, where + ": evaluations_by_phase");
    Take(*phases, "hill_climbing", s.hc_evaluations, where + ": evaluations_by_phase");
    Take(*phases, "hc_confirmation", s.confirmation_evaluations, where + ": evaluations_by_phase");
  }
  Take(j, "hc_evaluations_by_climber", s.climber_evaluations, where);
  if (const auto climbers = j.find("hc_climbers"); climbers != j.end() && !climbers->is_null())
    s.climbers = ClimbersFromJson(*climbers, where);
  Take(j, "wall_seconds", s.wall_seconds, where);
  Take(j, "workers_seen", s.workers_seen, where);
  Take(j, "dispatch", s.dispatch, where);
  return s;
}

RunSummary ReadSummary(const std::string& path) { return ParseSummary(ReadFile(path), path); }

}  // namespace cgnp
