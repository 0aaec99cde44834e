// cgnp-worker: evaluates CGNP networks. Subcommands for working with networks by hand
// (trace, describe, encode, decode, convert), for evaluating them (eval) and for drawing
// an episode (render).
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/eval_commands.h"
#include "cli/network_commands.h"
#include "cli/render_command.h"
#include "util/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{"cgnp-worker: evaluates CGNP networks"};
  app.require_subcommand(1);
  cgnp::Command chosen;
  cgnp::AddNetworkCommands(app, chosen);
  cgnp::AddEvalCommands(app, chosen);
  cgnp::AddRenderCommand(app, chosen);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }
  try {
    return chosen();
  } catch (const cgnp::InputError& e) {
    std::cerr << "cgnp-worker: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cgnp-worker: internal error: " << e.what() << "\n";
    return 1;
  }
}
