#ifndef CGNP_WORKER_CLI_EVAL_COMMANDS_H_
#define CGNP_WORKER_CLI_EVAL_COMMANDS_H_

#include <string>

#include "cli/network_commands.h"
#include "proto/scenario.pb.h"

namespace cgnp {

// The scenario in the file `path` (LoadScenario), with `shots` shots when it is positive
// (--shots; goal scenarios only, an InputError naming the file otherwise) and the pb::Platform
// in protobuf text `platform` merged into its platform (--platform; resolved again, so that
// a value out of range is an InputError naming the flag).
pb::Scenario ScenarioOf(const std::string& path, int shots, const std::string& platform = "");

// Adds --platform, the text of ScenarioOf's `platform`, to `cmd`.
void AddPlatformOption(CLI::App& cmd, std::string& platform);

// Adds `eval` (a network in a scenario, printed as JSON) to `app`.
void AddEvalCommands(CLI::App& app, Command& chosen);

}  // namespace cgnp

#endif  // CGNP_WORKER_CLI_EVAL_COMMANDS_H_
