#ifndef CGNP_COORDINATOR_REPORT_STAGE_REPORT_H_
#define CGNP_COORDINATOR_REPORT_STAGE_REPORT_H_

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "report/stage_run.h"

namespace cgnp::report {

// Writes a stage's report into its folder, each file through a temporary file and a rename:
//   fitness.png, fitness.svg   maximum and mean fitness per generation (generations.csv);
//   network.dot                the trained network (best.textproto), and network.svg when
//                              Graphviz's dot is on PATH;
//   episode.png                an episode of the trained network in the training scenario
//                              with the training evaluation seed (as `cgnp-worker render`);
//   heldout.json               the held-out evaluation on `heldout_seed` (which must differ
//                              from the training evaluation seed): the trained network and
//                              the stage's references, goal stages on 1000 shots;
//   report.md                  all of it, beside the thesis's figures for the stage.
// Returns heldout.json's content. Throws InputError for a folder, file or option that is
// missing or wrong, naming it.
nlohmann::json WriteStageReport(const StageRunOptions& options, std::uint64_t heldout_seed);
// The same, for a stage folder already read.
nlohmann::json WriteStageReport(const StageRun& run, std::uint64_t heldout_seed);

}  // namespace cgnp::report

#endif  // CGNP_COORDINATOR_REPORT_STAGE_REPORT_H_
