#ifndef CGNP_WORKER_CLI_NETWORK_COMMANDS_H_
#define CGNP_WORKER_CLI_NETWORK_COMMANDS_H_

#include <CLI/CLI.hpp>

#include <functional>

namespace cgnp {

// A subcommand's work, run after the command line parsed; returns the exit status. Input
// errors are thrown as InputError and reported by main.
using Command = std::function<int()>;

// Adds `trace`, `describe`, `encode`, `decode` and `convert` to `app`; the command chosen
// is stored in `chosen`.
void AddNetworkCommands(CLI::App& app, Command& chosen);

}  // namespace cgnp

#endif  // CGNP_WORKER_CLI_NETWORK_COMMANDS_H_
