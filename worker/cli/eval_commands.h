#ifndef CGNP_WORKER_CLI_EVAL_COMMANDS_H_
#define CGNP_WORKER_CLI_EVAL_COMMANDS_H_

#include "cli/network_commands.h"

namespace cgnp {

// Adds `eval` (a network in a scenario, printed as JSON) to `app`.
void AddEvalCommands(CLI::App& app, Command& chosen);

}  // namespace cgnp

#endif  // CGNP_WORKER_CLI_EVAL_COMMANDS_H_
