#include "report_command.h"

#include <cstdio>

#include "report/pipeline_report.h"
#include "report/stage.h"
#include "report/stage_report.h"
#include "util/input_error.h"
#include "util/flag_checks.h"

namespace cgnp {

CLI::App* AddReportCommand(CLI::App& app, ReportOptions& options) {
  CLI::App* cmd = app.add_subcommand("report", "Write a stage's report (pictures, held-out evaluation, report.md) "
                                               "or the pipeline's report.md");
  CLI::Option* stage_dir = cmd->add_option("--stage-dir", options.stage_dir, "A trained stage's folder (DIR/<stage>)");
  CLI::Option* pipeline_dir =
      cmd->add_option("--pipeline-dir", options.pipeline_dir, "The pipeline's folder (holding DIR/<stage> folders)");
  stage_dir->excludes(pipeline_dir);
  cmd->add_option("--stage", options.stage, "The stage (default: the folder's name): " + report::StageNames());
  cmd->add_option("--config", options.config, "The stage's training config (default: summary.json's config_path)")
      ->each([&options](const std::string&) { options.config_given = true; });
  cmd->add_option("--preset", options.preset, "Its preset, '' for none (default: summary.json's)")
      ->each([&options](const std::string&) { options.preset_given = true; });
  cmd->add_option("--heldout-seed", options.heldout_seed,
                  "Seed of the held-out evaluation, never used in training (default " +
                      std::to_string(report::kDefaultHeldoutSeed) + ")")
      ->check(UnsignedInteger64());
  return cmd;
}

int RunReport(const ReportOptions& options) {
  if (options.stage_dir.empty() == options.pipeline_dir.empty())
    throw InputError("report: give --stage-dir DIR/<stage> or --pipeline-dir DIR");
  if (!options.stage.empty() && !report::StageFromName(options.stage))
    throw InputError("report: --stage " + options.stage + ": no such stage (" + report::StageNames() + ")");
  if (!options.stage_dir.empty()) {
    report::StageRunOptions stage;
    stage.dir = options.stage_dir;
    stage.stage = options.stage;
    if (options.config_given) stage.config = options.config;
    if (options.preset_given) stage.preset = options.preset;
    report::WriteStageReport(stage, options.heldout_seed);
    std::printf("%s/report.md\n", options.stage_dir.c_str());
    return 0;
  }
  if (!options.stage.empty() || options.config_given || options.preset_given)
    throw InputError("report: --stage, --config and --preset go with --stage-dir, not --pipeline-dir");
  report::WritePipelineReport(options.pipeline_dir, options.heldout_seed);
  std::printf("%s/report.md\n", options.pipeline_dir.c_str());
  return 0;
}

}  // namespace cgnp
