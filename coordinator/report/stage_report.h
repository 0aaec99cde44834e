#ifndef CGNP_COORDINATOR_REPORT_STAGE_REPORT_H_
#define CGNP_COORDINATOR_REPORT_STAGE_REPORT_H_

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "report/stage_run.h"

namespace cgnp::report {

// Writes a stage's report into its folder, each file through a temporary file and a rename:
//   fitness.png, fitness.svg   maximum and mean fitness per generation (generations.csv;
//                              with seeds.json, each seed's maximum thinly behind);
//   network.dot                the trained network (best.textproto), and network.svg when
//                              Graphviz's dot is on PATH;
//   episode.png                an episode of the trained network in the training scenario
//                              with the training evaluation seed (as `cgnp-worker render`);
//   heldout.json               the held-out evaluation on `heldout_seed` (which must differ
//                              from the training evaluation seed), all on the same shots
//                              (goal stages 1000): the ladder (template, gen0_best, ga_best,
//                              trained; files an older folder lacks are left out), the
//                              stage's references and the thesis's networks in our world;
//                              with seeds.json, "seeds": every seed's ladder and their
//                              aggregation (seed_summary.h);
//   report.md                  all of it, beside the thesis's figures for the stage, with
//                              what training added (training_added.h) and, with seeds, the
//                              section "Across N training seeds".
// Returns heldout.json's content. Throws InputError for a folder, file or option that is
// missing or wrong, naming it.
nlohmann::json WriteStageReport(const StageRunOptions& options, std::uint64_t heldout_seed);
// The same, for a stage folder already read.
nlohmann::json WriteStageReport(const StageRun& run, std::uint64_t heldout_seed);

}  // namespace cgnp::report

#endif  // CGNP_COORDINATOR_REPORT_STAGE_REPORT_H_
