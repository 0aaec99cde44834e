#ifndef CGNP_WORKER_CLI_RENDER_COMMAND_H_
#define CGNP_WORKER_CLI_RENDER_COMMAND_H_

#include "cli/network_commands.h"

namespace cgnp {

// Adds `render` (a picture of the field and an episode of a scenario, .svg or .png) to
// `app`.
void AddRenderCommand(CLI::App& app, Command& chosen);

}  // namespace cgnp

#endif  // CGNP_WORKER_CLI_RENDER_COMMAND_H_
