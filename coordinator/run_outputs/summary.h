#ifndef CGNP_COORDINATOR_RUN_OUTPUTS_SUMMARY_H_
#define CGNP_COORDINATOR_RUN_OUTPUTS_SUMMARY_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_outputs/climber_summary.h"

namespace cgnp {

// summary.json in a run folder: what a training run was and how it ended. One JSON object;
// a finished run ("status": "done") has its results, a run that did not finish ("failed",
// "interrupted") its message and how far it got. scripts/train.sh greps for
// '"status": "done"', so the writer keeps JsonText's layout.
//
// schema_version 1 added schema_version, config_path and config_content_hash. Summaries
// written before (version 0) read with those left empty, and preset empty when they have
// none; a summary of a version newer than this code's is refused (InputError).
inline constexpr char kSummaryFile[] = "summary.json";
inline constexpr int kSummarySchemaVersion = 1;

inline constexpr char kStatusDone[] = "done";

struct RunSummary {
  int schema_version = kSummarySchemaVersion;
  std::string name;                     // the config's name
  std::optional<std::string> preset;    // "" for none; absent in summaries of old failures
  std::string config_path;              // absolute, as trained; "" before version 1
  std::string config_content_hash;      // of the config file's bytes (Hex64(Fnv1a64)); "" before 1
  std::optional<std::string> optimizer; // train --optimizer, when it overrode the config's
  std::string status;                   // "done", "failed", "interrupted"

  // A finished run.
  double best_fitness = 0, ga_best_fitness = 0, hc_best_fitness = 0;
  bool hc_local_max_reached = false;
  std::map<std::string, double> best_metrics;   // the best network's scenario metrics
  std::optional<double> template_fitness;       // when the GA was seeded with the template

  // A run that did not finish.
  std::string message;
  int generation = -1;                  // GA generations done

  // Every run.
  int hc_rounds = 0;
  std::uint64_t evaluations = 0;
  // Where they went ("evaluations_by_phase", "hc_evaluations_by_climber"): the GA's and hill
  // climbing's (ga + hc = evaluations), and hill climbing's per climber, in the order they were chosen (best first).
  // Zero and empty in summaries written before they were kept.
  std::uint64_t ga_evaluations = 0, hc_evaluations = 0;
  // Hill climbing's confirmation evaluations (a genome on one confirmation seed each; in this
  // process, not counted in `evaluations`): "hc_confirmation", written when not 0.
  std::uint64_t confirmation_evaluations = 0;
  std::vector<std::uint64_t> climber_evaluations;
  // Each climber's account (climber_summary.h), in the same order ("hc_climbers"); empty in
  // summaries written before it was kept.
  std::vector<ClimberSummary> climbers;
  // What measures time or the machine: the only fields two runs of one config may differ in.
  double wall_seconds = 0;              // training time, summed over the runs a resume continues
  int workers_seen = 0;
  nlohmann::json dispatch = nlohmann::json::object();   // the evaluator's counters

  bool done() const { return status == kStatusDone; }
};

// Writes `summary` to `path` through a temporary file and a rename.
void WriteSummary(const std::string& path, const RunSummary& summary);

// Reads `path`. Throws InputError naming the file for one that is missing, not JSON, of a
// newer schema, or has a field of the wrong type.
RunSummary ReadSummary(const std::string& path);

// The same, for text already read; `where` names it in errors.
RunSummary ParseSummary(const std::string& text, const std::string& where);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_RUN_OUTPUTS_SUMMARY_H_
