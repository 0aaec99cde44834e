// cgnp-worker: evaluates CGNP networks. Subcommands for working with networks by hand
// (trace, describe, encode, decode, convert), for evaluating them (eval, and calibrate: the
// thesis's own networks beside its figures) and for drawing
// an episode (render); `serve` (also with no subcommand) is the evaluation service over DDS.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/calibrate_command.h"
#include "cli/eval_commands.h"
#include "cli/network_commands.h"
#include "cli/render_command.h"
#include "cli/serve_command.h"
#include "util/flag_checks.h"
#include "util/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{"cgnp-worker: evaluates CGNP networks"};
  app.require_subcommand(0, 1);
  cgnp::UseOneLineFlagErrors(app, "cgnp-worker");
  cgnp::Command chosen;
  cgnp::AddNetworkCommands(app, chosen);
  cgnp::AddEvalCommands(app, chosen);
  cgnp::AddCalibrateCommand(app, chosen);
  cgnp::AddRenderCommand(app, chosen);
  cgnp::AddServeCommand(app, chosen);
  app.allow_extras();   // after the subcommands, which stay strict: extras here are serve's
  try {
    app.parse(argc, argv);
    std::vector<std::string> extras = app.remaining();
    if (!chosen) {
      // No subcommand: `serve` with these arguments (parse takes them in reverse order).
      extras.insert(extras.begin(), "serve");
      std::reverse(extras.begin(), extras.end());
      app.parse(extras);
    } else if (!extras.empty()) {
      throw CLI::ExtrasError(extras);
    }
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
