#include "cli/eval_commands.h"

#include <iostream>
#include <memory>

#include "cgnp/network_io.h"
#include "scenarios/evaluation.h"
#include "scenarios/frame_log.h"
#include "scenarios/scenario_config.h"
#include "scenarios/scenario_types.h"
#include "util/input_error.h"
#include "util/text_file.h"
#include "util/text_proto.h"
#include "util/flag_checks.h"

namespace cgnp {
namespace {

struct EvalOptions {
  std::string network;
  std::string scenario;
  std::uint64_t seed = kDefaultSeed;
  int shots = 0;   // 0: the scenario's own
  std::string platform;   // a pb::Platform's text merged into the scenario's
  std::string frames;   // a CSV of every step, when given
};

int RunEval(const EvalOptions& options) {
  const pb::Scenario scenario = ScenarioOf(options.scenario, options.shots, options.platform);
  std::unique_ptr<Network> network = LoadNetwork(options.network);
  FrameLog frame_log;
  const Evaluation evaluation =
      Evaluate(network.get(), scenario, options.seed, options.frames.empty() ? nullptr : &frame_log);
  if (!options.frames.empty()) WriteFileAtomically(options.frames, frame_log.csv());
  std::cout << EvaluationToJson(evaluation).dump() << "\n" << std::flush;
  return 0;
}

}  // namespace

pb::Scenario ScenarioOf(const std::string& path, int shots, const std::string& platform) {
  pb::Scenario scenario = LoadScenario(path);
  if (!platform.empty()) {
    pb::Platform override;
    ParseTextProto(platform, "--platform", &override);
    scenario.mutable_platform()->MergeFrom(override);
    scenario = ResolveScenario(scenario, path + " with --platform");
  }
  if (shots > 0) {
    const ScenarioType* type = FindScenarioType(scenario.kind_case());   // resolved: one is set
    if (!type->set_shots) throw InputError(path + ": --shots: this scenario has no shots");
    type->set_shots(scenario, shots);
  }
  return scenario;
}

void AddPlatformOption(CLI::App& cmd, std::string& platform) {
  cmd.add_option("--platform", platform,
                 "Platform override, protobuf text merged into the scenario's ('robot_body: ELEVEN_PIECES')");
}

void AddEvalCommands(CLI::App& app, Command& chosen) {
  auto eval = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand("eval", "Evaluate a network in a scenario; prints {fitness, metrics} as JSON");
  cmd->add_option("--network", eval->network, "Network file (text format or thesis XML)")->required();
  cmd->add_option("--scenario", eval->scenario, "Scenario file (configs/scenarios/*.textproto)")->required();
  cmd->add_option("--seed", eval->seed, "Seed of the scenario's random draws (default 0)")->check(UnsignedInteger64());
  cmd->add_option("--shots", eval->shots, "Number of shots (goal scenarios only)")->check(CLI::Range(1, 10000000));
  AddPlatformOption(*cmd, eval->platform);
  cmd->add_option("--frames", eval->frames,
                  "Also write every step's robot and ball positions, velocities and wheel commands "
                  "to this CSV file (written whole or not at all)");
  cmd->callback([eval, &chosen] { chosen = [eval] { return RunEval(*eval); }; });
}

}  // namespace cgnp
