#ifndef CGNP_WORKER_CLI_EVAL_COMMANDS_H_
#define CGNP_WORKER_CLI_EVAL_COMMANDS_H_

#include <string>

#include "cli/network_commands.h"
#include "proto/scenario.pb.h"

namespace cgnp {

// The scenario in the file `path` (LoadScenario), with `shots` shots when it is positive
// (--shots; goal scenarios only, an InputError naming the file otherwise).
pb::Scenario ScenarioOf(const std::string& path, int shots);

// Adds `eval` (a network in a scenario, printed as JSON) to `app`.
void AddEvalCommands(CLI::App& app, Command& chosen);

}  // namespace cgnp

#endif  // CGNP_WORKER_CLI_EVAL_COMMANDS_H_
