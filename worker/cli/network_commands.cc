#include "cli/network_commands.h"

#include <iostream>
#include <memory>
#include <sstream>

#include "cgnp/describe.h"
#include "cgnp/genome.h"
#include "cgnp/network_io.h"
#include "cli/genome_file.h"
#include "util/input_error.h"
#include "util/flag_checks.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

// Everything a command prints is built first and written at the end, so that an input
// error leaves no partial output behind.
int Print(const std::string& text) {
  std::cout << text << std::flush;
  return 0;
}

void SetVariable(FixedEnvironment& env, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const auto id = FindVariable(assignment.substr(0, eq));
  if (eq == std::string::npos || !id)
    throw InputError("--set " + assignment + ": expected VARIABLE=VALUE with a variable of: " + VariableNames());
  try {
    env.Set(*id, std::stod(assignment.substr(eq + 1)));
  } catch (const std::exception&) {
    throw InputError("--set " + assignment + ": the value is not a number");
  }
}

struct TraceOptions {
  std::string network;
  int executions = 1;
  std::vector<std::string> assignments;
};

int RunTrace(const TraceOptions& options) {
  std::unique_ptr<Network> network = LoadNetwork(options.network);
  FixedEnvironment env;
  for (const auto& a : options.assignments) SetVariable(env, a);
  std::ostringstream csv;
  CsvTraceWriter writer(csv);
  ExecutionContext ctx{env, pb::TARGET_BALL, &writer, 1};
  for (int i = 0; i < options.executions; ++i) network->Execute(ctx);
  return Print(csv.str());
}

}  // namespace

void AddNetworkCommands(CLI::App& app, Command& chosen) {
  auto trace = std::make_shared<TraceOptions>();
  CLI::App* cmd = app.add_subcommand("trace", "Print a network's execution trace as CSV");
  cmd->add_option("--network", trace->network, "Network file (text format or thesis XML)")->required();
  cmd->add_option("--executions", trace->executions, "Number of executions")->check(CLI::Range(1, 100000000));
  cmd->add_option("--set", trace->assignments, "VARIABLE=VALUE: a fixed environment value (default 0)");
  cmd->callback([trace, &chosen] { chosen = [trace] { return RunTrace(*trace); }; });

  auto network = std::make_shared<std::string>();
  cmd = app.add_subcommand("describe", "Print a network's nodes, genes and solution space as JSON");
  cmd->add_option("--network", *network, "Network file")->required();
  cmd->callback([network, &chosen] {
    chosen = [network] { return Print(DescribeNetwork(*LoadNetwork(*network)).dump(2) + "\n"); };
  });

  cmd = app.add_subcommand("encode", "Print the genome of a network's current values, one gene per line");
  cmd->add_option("--network", *network, "Network file")->required();
  cmd->callback([network, &chosen] {
    chosen = [network] { return Print(GenomeToText(Encode(*LoadNetwork(*network)))); };
  });

  auto genome = std::make_shared<std::string>();
  cmd = app.add_subcommand("decode", "Print the network a genome makes of a template, in text format");
  cmd->add_option("--network", *network, "Template network file")->required();
  cmd->add_option("--genome", *genome, "Genome file (numbers separated by spaces, commas or lines)")->required();
  cmd->callback([network, genome, &chosen] {
    chosen = [network, genome] {
      auto templ = LoadNetwork(*network);
      const Genome values = ParseGenomeText(ReadFile(*genome), *genome);
      std::unique_ptr<Network> decoded;
      try {
        decoded = Decode(*templ, values);
      } catch (const InputError& e) {
        throw InputError(*genome + ": " + e.what());
      }
      return Print(NetworkToText(NetworkToProto(*decoded, true)));
    };
  });

  auto out = std::make_shared<std::string>();
  auto inline_files = std::make_shared<bool>(false);
  cmd = app.add_subcommand("convert", "Write a network (e.g. a thesis XML file) in the project's text format");
  cmd->add_option("--network", *network, "Network file")->required();
  cmd->add_option("--out", *out, "Output file (written whole or not at all); - for stdout")->required();
  cmd->add_flag("--inline", *inline_files, "Write nested network files out in full");
  cmd->callback([network, out, inline_files, &chosen] {
    chosen = [network, out, inline_files] {
      const std::string text = NetworkToText(NetworkToProto(*LoadNetwork(*network), *inline_files));
      if (*out == "-") return Print(text);
      WriteFileAtomically(*out, text);
      return 0;
    };
  });
}

}  // namespace cgnp
