#ifndef CGNP_COORDINATOR_REPORT_COMMAND_H_
#define CGNP_COORDINATOR_REPORT_COMMAND_H_

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "report/heldout.h"

namespace cgnp {

struct ReportOptions {
  std::string stage_dir;
  std::string pipeline_dir;
  std::string stage;
  std::string config;
  bool config_given = false;
  std::string preset;        // "" for none, when given
  bool preset_given = false;
  std::uint64_t heldout_seed = report::kDefaultHeldoutSeed;
};

// Adds `report` to `app`, filling `options`; returns the subcommand.
CLI::App* AddReportCommand(CLI::App& app, ReportOptions& options);

// `cgnp-coordinator report --stage-dir DIR/<stage>`: the stage's pictures, held-out
// evaluation and report.md (coordinator/report/stage_report.h); `--pipeline-dir DIR`: DIR's
// report.md over every stage (coordinator/report/pipeline_report.h). Prints the reports
// written; exit status 0, or InputError (status 2) for bad input.
int RunReport(const ReportOptions& options);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_REPORT_COMMAND_H_
