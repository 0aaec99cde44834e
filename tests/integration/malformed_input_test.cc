// Every kind of program input, malformed, given to the real binaries (CGNP_WORKER_BIN,
// CGNP_COORDINATOR_BIN): configs, networks (text, thesis XML, nested and referenced files),
// genomes, scenarios, both programs' flags and DDS configs. Each case must end within 5 s
// with exit status 2, nothing on stdout, and one line on stderr naming the file (and the
// place in it) or the flag: never a crash, a hang, or a silently wrapped value.
//
// The table is run in parallel (a few cases at a time) so that it stays well under 20 s;
// the checks are made afterwards, one case at a time, each failure naming its case.
#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "command_runner.h"
#include "util/child_process.h"

namespace {

namespace fs = std::filesystem;
using namespace cgnp::testing;

#if defined(__SANITIZE_ADDRESS__)
// Under ASan + UBSan the programs run several times slower (measured: the slowest case took
// 0.71 s in a plain build, 5.67 s in the sanitizer build on a loaded machine); the bound is
// there to catch hangs, not to time them.
constexpr auto kCaseTimeLimit = std::chrono::seconds(15);
#else
constexpr auto kCaseTimeLimit = std::chrono::seconds(5);
#endif

// One malformed input. `{d}` in files' names, contents, args and `expect` stands for the
// case's own folder, `{src}` for the source tree.
struct Case {
  std::string name;
  std::string program;                           // kWorker or kCoordinator
  std::map<std::string, std::string> files;      // written into the case's folder first
  std::vector<std::string> args;
  std::string expect;                            // stderr contains this (the file and place, or the flag)
  std::function<void(const fs::path&)> setup = {};   // anything files cannot make (FIFOs, sparse files)
  std::string refuse = "";                       // stderr must not contain this
  bool other_lines = false;   // other lines may come first (Cyclone's own reason, the worker's log)
};

const std::string kWorker = CGNP_WORKER_BIN;
const std::string kCoordinator = CGNP_COORDINATOR_BIN;
const std::string kNetwork = "{src}/configs/networks/goal_defending.textproto";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

std::string Repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

// --- Inputs -------------------------------------------------------------------------------

const std::string kLeaf = "nodes { connections: 0 set_wheels { speed_left: 0.5 } }\n";

// A text network whose one node is a sub-network, `levels` deep, inline.
std::string NestedText(int levels) {
  return Repeat("nodes { connections: 0 network { inline { ", levels) + kLeaf + Repeat("} } }\n", levels);
}

// Thesis XML networks nested `levels` deep.
std::string NestedXml(int levels) {
  const std::string open =
      "<GNP_NodeProcessing_GNP executionTime=\"1\" connectionNumber=\"1\" optimizeCon=\"0\" con0=\"0\" "
      "start=\"0\" root=\"0\" optimizeGNP=\"0\">";
  return Repeat(open, levels + 1) + Repeat("</GNP_NodeProcessing_GNP>", levels + 1);
}

// A config training the Goal Defending template on the smoke scenario, with `extra` lines.
std::string Config(const std::string& extra = "",
                   const std::string& network = kNetwork,
                   const std::string& scenario = "{src}/configs/scenarios/smoke_goal_defending.textproto") {
  return "name: \"bad\"\nnetwork: \"" + network + "\"\nscenario: \"" + scenario + "\"\n" +
         "ga { population: 4 generations: 1 }\n" + extra + "\n";
}

// Config() with its ga settings replaced by `ga`.
std::string ConfigGa(const std::string& ga) {
  return Replace(Config(), "ga { population: 4 generations: 1 }", "ga { " + ga + " }");
}

std::vector<std::string> Train(const std::vector<std::string>& more = {}) {
  std::vector<std::string> args = {"train", "--config", "{d}/c.textproto", "--out", "{d}/out", "--in-process"};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// A config case: `cgnp-coordinator train` of c.textproto.
Case ConfigCase(const std::string& name, const std::string& config, const std::string& expect) {
  return {name, kCoordinator, {{"c.textproto", config}}, Train(), expect};
}

// A network case: `cgnp-worker describe` of n.textproto (or another file of `files`).
Case NetworkCase(const std::string& name, std::map<std::string, std::string> files, const std::string& expect,
                 const std::string& network = "n.textproto") {
  return {name, kWorker, std::move(files), {"describe", "--network", "{d}/" + network}, expect};
}

// `cgnp-worker decode` of the genome `path` (a file of `files`, or a special one).
Case DecodeCase(const std::string& name, const std::string& path, const std::string& expect,
                std::map<std::string, std::string> files = {}) {
  return {name, kWorker, std::move(files), {"decode", "--network", kNetwork, "--genome", path}, expect};
}
Case GenomeCase(const std::string& name, const std::string& genome, const std::string& expect) {
  return DecodeCase(name, "{d}/g.txt", expect, {{"g.txt", genome}});
}

// `cgnp-worker eval` in the scenario `path`.
Case EvalCase(const std::string& name, const std::string& path, const std::string& expect,
              std::map<std::string, std::string> files = {}) {
  return {name, kWorker, std::move(files), {"eval", "--network", kNetwork, "--scenario", path}, expect};
}
Case ScenarioCase(const std::string& name, const std::string& scenario, const std::string& expect) {
  return EvalCase(name, "{d}/s.textproto", expect, {{"s.textproto", scenario}});
}

Case ServeDdsCase(const std::string& name, const std::string& xml, const std::string& expect) {
  return {name, kWorker, {{"dds.xml", xml}}, {"serve", "--dds-config", "{d}/dds.xml"}, expect};
}

void MakeFifo(const fs::path& dir) { ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0); }
void MakeSparse(const fs::path& dir) {
  WriteAll(dir / "huge", "");
  fs::resize_file(dir / "huge", std::uintmax_t{100} << 20);
}

// Files level0..level{depth}: each of the first `depth` has `fan` sub-network nodes all
// referring to the next; the last is a leaf. fan^depth nodes in all.
std::map<std::string, std::string> FanOut(int fan, int depth) {
  std::map<std::string, std::string> files;
  for (int level = 0; level < depth; ++level)
    files["level" + std::to_string(level) + ".textproto"] =
        Repeat("nodes { connections: 0 network { file: \"level" + std::to_string(level + 1) + ".textproto\" } }\n", fan);
  files["level" + std::to_string(depth) + ".textproto"] = kLeaf;
  return files;
}

// Files chain0..chain{n}: each nests `inline_levels` inline, then refers to the next file.
std::map<std::string, std::string> Chain(int n, int inline_levels) {
  std::map<std::string, std::string> files;
  for (int i = 0; i < n; ++i)
    files["chain" + std::to_string(i) + ".textproto"] =
        Repeat("nodes { connections: 0 network { inline { ", inline_levels) +
        "nodes { connections: 0 network { file: \"chain" + std::to_string(i + 1) + ".textproto\" } }\n" +
        Repeat("} } }\n", inline_levels);
  files["chain" + std::to_string(n) + ".textproto"] = kLeaf;
  return files;
}

std::string ThesisXmlWith(const std::string& from, const std::string& to) {
  return Replace(ReadAll(Source("configs/thesis/appendix_c_goal_defending.xml")), from, to);
}

const std::string kGoodDds = "{src}/configs/dds/loopback.xml";
const std::string kTwentyDigits = "99999999999999999999";

std::vector<Case> Cases() {
  const std::string smoke = Config();
  std::vector<Case> cases = {
      // --- Training configs ---
      ConfigCase("config_not_text_format", "name: \"x\" {{{", "{d}/c.textproto:1:"),
      ConfigCase("config_unknown_field", Config("colour: 3"), "{d}/c.textproto:5:"),
      ConfigCase("config_p_crossover_nan", ConfigGa("population: 4 p_crossover: nan"), "{d}/c.textproto: ga.p_crossover"),
      ConfigCase("config_reassign_bound_inf", Config("dispatch { reassign_bound_s: inf }"),
                 "{d}/c.textproto: dispatch.reassign_bound_s"),
      ConfigCase("config_task_timeout_minus_inf", Config("dispatch { task_timeout_s: -inf }"),
                 "{d}/c.textproto: dispatch.task_timeout_s"),
      ConfigCase("config_verify_fraction_nan", Config("dispatch { verify_fraction: nan }"),
                 "{d}/c.textproto: dispatch.verify_fraction"),
      ConfigCase("config_name_raw_not_utf8", "name: \"b\xff\xfe\"\n", "{d}/c.textproto:1:9: not valid UTF-8"),
      ConfigCase("config_name_escaped_not_utf8", Replace(smoke, "name: \"bad\"", "name: \"b\\377d\""),
                 "{d}/c.textproto: name: not valid UTF-8"),
      ConfigCase("config_preset_name_not_utf8", Config("presets { name: \"\\300\\200\" }"),
                 "{d}/c.textproto: presets[0].name: not valid UTF-8"),
      ConfigCase("config_population_out_of_int32", ConfigGa("population: 99999999999"), "{d}/c.textproto:4:"),
      ConfigCase("config_population_too_small", ConfigGa("population: 1"), "{d}/c.textproto: ga.population"),
      ConfigCase("config_seed_negative", Config("seed: -1"), "{d}/c.textproto:5:"),
      ConfigCase("config_seed_twenty_digits", Config("seed: " + kTwentyDigits), "{d}/c.textproto:5:"),
      ConfigCase("config_batch_size_range", Config("dispatch { batch_size: 5000 }"), "{d}/c.textproto: dispatch.batch_size"),
      ConfigCase("config_no_optimizer", ConfigGa("optimizer: \"nope\""), "{d}/c.textproto: ga.optimizer"),
      ConfigCase("config_network_dev_zero", Config("", "/dev/zero"), "/dev/zero: is a device"),
      ConfigCase("config_network_folder", Config("", "{d}"), "{d}: is a folder"),
      ConfigCase("config_network_fifo", Config("", "{d}/fifo"), "{d}/fifo: is a FIFO"),
      ConfigCase("config_network_missing", Config("", "{d}/none.textproto"), "{d}/none.textproto: cannot open"),
      ConfigCase("config_scenario_dev_zero",
                 Config("", kNetwork, "/dev/zero"), "/dev/zero: is a device"),
      ConfigCase("config_no_network", "scenario: \"s\"\n", "{d}/c.textproto: network"),
      {"config_is_folder", kCoordinator, {}, {"train", "--config", "{d}", "--out", "{d}/out", "--in-process"},
       "{d}: is a folder"},
      {"config_is_dev_zero", kCoordinator, {}, {"train", "--config", "/dev/zero", "--out", "{d}/out", "--in-process"},
       "/dev/zero: is a device"},
      {"config_is_fifo", kCoordinator, {}, {"train", "--config", "{d}/fifo", "--out", "{d}/out", "--in-process"},
       "{d}/fifo: is a FIFO"},
      {"config_too_large", kCoordinator, {}, {"train", "--config", "{d}/huge", "--out", "{d}/out", "--in-process"},
       "{d}/huge: is larger than"},
      {"config_unknown_preset", kCoordinator, {{"c.textproto", smoke}}, Train({"--preset", "nope"}),
       "{d}/c.textproto: no preset"},

      // --- Networks, text format ---
      NetworkCase("network_nested_100000_deep", {{"n.textproto", NestedText(100000)}}, "{d}/n.textproto:1:"),
      NetworkCase("network_nested_40_inline", {{"n.textproto", NestedText(40)}}, "{d}/n.textproto:1:"),
      NetworkCase("network_nested_44_through_files", Chain(11, 3), "{d}/chain", "chain0.textproto"),
      NetworkCase("network_fan_out_of_files", FanOut(8, 12), "{d}/level", "level0.textproto"),
      NetworkCase("network_file_cycle", {{"n.textproto", "nodes { connections: 0 network { file: \"n.textproto\" } }"}},
                  "{d}/n.textproto: nodes[0].network"),
      NetworkCase("network_reference_dev_zero", {{"n.textproto", "nodes { connections: 0 network { file: \"/dev/zero\" } }"}},
                  "{d}/n.textproto: nodes[0].network.file: /dev/zero: is a device"),
      NetworkCase("network_reference_folder", {{"n.textproto", "nodes { connections: 0 network { file: \".\" } }"}},
                  "{d}/n.textproto: nodes[0].network.file: {d}/.: is a folder"),
      NetworkCase("network_reference_fifo", {{"n.textproto", "nodes { connections: 0 network { file: \"fifo\" } }"}},
                  "{d}/n.textproto: nodes[0].network.file: {d}/fifo: is a FIFO"),
      NetworkCase("network_name_raw_not_utf8", {{"n.textproto", "name: \"\xc3\x28\"\n" + kLeaf}},
                  "{d}/n.textproto:1:8: not valid UTF-8"),
      NetworkCase("network_node_name_escaped_not_utf8",
                  {{"n.textproto", "nodes { name: \"\\355\\240\\200\" connections: 0 set_wheels { } }"}},
                  "{d}/n.textproto: nodes[0].name: not valid UTF-8"),
      NetworkCase("network_nested_name_not_utf8",
                  {{"n.textproto", "nodes { connections: 0 network { inline { name: \"\\377\" " + kLeaf + "} } }"}},
                  "{d}/n.textproto: nodes[0].network.inline.name: not valid UTF-8"),
      NetworkCase("network_layout_nan", {{"n.textproto", "nodes { connections: 0 layout { x: nan } set_wheels { } }"}},
                  "{d}/n.textproto: nodes[0].layout.x"),
      NetworkCase("network_time_cost_inf", {{"n.textproto", "nodes { connections: 0 time_cost: inf set_wheels { } }"}},
                  "{d}/n.textproto: nodes[0].time_cost"),
      NetworkCase("network_compare_nan",
                  {{"n.textproto", "nodes { connections: [0, 0] if_statement { variable: \"LeftGoalInterceptDistance\" "
                                   "comparison: LESS compare: nan } }"}},
                  "{d}/n.textproto: nodes[0].if_statement.compare"),
      NetworkCase("network_alleles_inf",
                  {{"n.textproto", "nodes { connections: 0 set_wheels { speed_alleles { max: inf } } }"}},
                  "{d}/n.textproto: nodes[0].set_wheels.speed_alleles.max"),
      NetworkCase("network_empty_file", {{"n.textproto", ""}}, "{d}/n.textproto: nodes"),
      NetworkCase("network_connection_out_of_range", {{"n.textproto", "nodes { connections: 7 set_wheels { } }"}},
                  "{d}/n.textproto: nodes[0].connections[0]"),
      NetworkCase("network_start_out_of_range", {{"n.textproto", "start: 3 " + kLeaf}}, "{d}/n.textproto: start"),
      NetworkCase("network_repeats_out_of_int32", {{"n.textproto", "nodes { repeats: 99999999999 }"}},
                  "{d}/n.textproto:1:"),
      NetworkCase("network_fll_file_dev_zero",
                  {{"n.textproto", "nodes { connections: 0 fuzzy_logic { fll_file: \"/dev/zero\" } }"}},
                  "{d}/n.textproto: nodes[0].fuzzy_logic.fll_file: /dev/zero: is a device"),
      NetworkCase("network_fll_file_not_utf8",
                  {{"n.textproto", "nodes { connections: 0 fuzzy_logic { fll_file: \"e.fll\" } }"},
                   {"e.fll", "Engine: \xff\n"}},
                  "{d}/n.textproto: nodes[0].fuzzy_logic.fll_file: {d}/e.fll:1:9: not valid UTF-8"),
      {"network_is_folder", kWorker, {}, {"describe", "--network", "{d}"}, "{d}: is a folder", {},
       "at least one node"},
      {"network_is_dev_zero", kWorker, {}, {"describe", "--network", "/dev/zero"}, "/dev/zero: is a device"},
      {"network_is_fifo", kWorker, {}, {"describe", "--network", "{d}/fifo"}, "{d}/fifo: is a FIFO"},
      {"network_too_large", kWorker, {}, {"describe", "--network", "{d}/huge"}, "{d}/huge: is larger than"},

      // --- Networks, thesis XML ---
      NetworkCase("xml_malformed", {{"n.xml", "<GNP_NodeProcessing_GNP><GNP_Robot_SetWheels"}}, "{d}/n.xml:1:", "n.xml"),
      // 20,000 levels: 3 MB of XML (100,000 would be 15 MB, slow to write on a loaded machine).
      NetworkCase("xml_nested_20000_deep", {{"n.xml", NestedXml(20000)}}, "{d}/n.xml:1:", "n.xml"),
      NetworkCase("xml_nested_40_deep", {{"n.xml", NestedXml(40)}}, "{d}/n.xml:1:", "n.xml"),
      NetworkCase("xml_not_utf8", {{"n.xml", ThesisXmlWith("LeftGoalInterceptD", "Left\xe9GoalInterceptD")}},
                  "{d}/n.xml:3:", "n.xml"),
      NetworkCase("xml_wrong_root", {{"n.xml", "<Network/>"}}, "{d}/n.xml:1:", "n.xml"),
      NetworkCase("xml_compare_nan", {{"n.xml", ThesisXmlWith("compare=\"5\"", "compare=\"nan\"")}}, "{d}/n.xml:3:",
                  "n.xml"),
      NetworkCase("xml_connection_huge", {{"n.xml", ThesisXmlWith("con0=\"1\"", "con0=\"" + kTwentyDigits + "\"")}},
                  "{d}/n.xml:3:", "n.xml"),

      // --- Genomes (cgnp-worker decode) ---
      GenomeCase("genome_nan", "0.5 nan 1\n", "{d}/g.txt:1:"),
      GenomeCase("genome_inf", "inf\n", "{d}/g.txt:1:"),
      GenomeCase("genome_overflow", "1 2\n1e999\n", "{d}/g.txt:2:"),
      GenomeCase("genome_not_numbers", "0.5 abc\n", "{d}/g.txt:1:"),
      GenomeCase("genome_wrong_length", "1 2 3\n", "{d}/g.txt"),
      DecodeCase("genome_dev_zero", "/dev/zero", "/dev/zero: is a device"),
      DecodeCase("genome_folder", "{d}", "{d}: is a folder"),

      // --- Scenarios (cgnp-worker eval) ---
      ScenarioCase("scenario_mass_nan", "platform { robot_mass_kg: nan } goal_defending { }",
                   "{d}/s.textproto: platform.robot_mass_kg"),
      ScenarioCase("scenario_top_speed_inf", "platform { robot_top_speed_mm_s: inf } goal_defending { }",
                   "{d}/s.textproto: platform.robot_top_speed_mm_s"),
      ScenarioCase("scenario_range_readable", "platform { wheel_track_mm: 1e300 } goal_defending { }",
                   "{d}/s.textproto: platform.wheel_track_mm"),
      ScenarioCase("scenario_not_utf8", "# caf\xe9\ngoal_defending { }", "{d}/s.textproto:1:6: not valid UTF-8"),
      ScenarioCase("scenario_unknown_field", "goal_defending { colour: 1 }", "{d}/s.textproto:1:"),
      ScenarioCase("scenario_no_kind", "", "{d}/s.textproto: no scenario"),
      EvalCase("scenario_dev_zero", "/dev/zero", "/dev/zero: is a device"),

      // --- cgnp-coordinator flags ---
      {"train_seed_negative", kCoordinator, {{"c.textproto", smoke}}, Train({"--seed", "-1"}), "--seed"},
      {"train_seed_twenty_digits", kCoordinator, {{"c.textproto", smoke}}, Train({"--seed", kTwentyDigits}), "--seed"},
      {"train_seed_not_a_number", kCoordinator, {{"c.textproto", smoke}}, Train({"--seed", "0x10"}), "--seed"},
      {"train_verify_fraction_nan", kCoordinator, {{"c.textproto", smoke}}, Train({"--verify-fraction", "nan"}),
       "--verify-fraction"},
      {"train_verify_fraction_above_1", kCoordinator, {{"c.textproto", smoke}}, Train({"--verify-fraction", "2"}),
       "--verify-fraction"},
      {"train_threads_100000", kCoordinator, {{"c.textproto", smoke}}, Train({"--threads", "100000"}), "--threads"},
      {"train_threads_negative", kCoordinator, {{"c.textproto", smoke}}, Train({"--threads", "-1"}), "--threads", {},
       "17976931348623157"},
      {"train_local_workers_negative", kCoordinator, {{"c.textproto", smoke}}, Train({"--local-workers", "-1"}),
       "--local-workers", {}, "17976931348623157"},
      {"train_seeds_0", kCoordinator, {{"c.textproto", smoke}}, Train({"--seeds", "0"}), "--seeds"},
      {"train_seeds_past_the_largest_seed", kCoordinator, {{"c.textproto", smoke}},
       Train({"--seed", "18446744073709551615", "--seeds", "2"}), "{d}/c.textproto: --seeds 2"},
      {"train_worker_binary_not_executable", kCoordinator, {{"c.textproto", smoke}},
       {"train", "--config", "{d}/c.textproto", "--out", "{d}/out", "--local-workers", "1", "--worker-binary",
        "{d}/c.textproto"},
       "{d}/c.textproto: --local-workers"},
      {"train_domain_999", kCoordinator, {{"c.textproto", smoke}}, Train({"--domain", "999"}), "--domain"},
      {"train_out_unwritable", kCoordinator, {{"c.textproto", smoke}},
       {"train", "--config", "{d}/c.textproto", "--out", "/proc/cgnp-malformed-input-test", "--in-process"},
       "/proc/cgnp-malformed-input-test: --out"},
      {"train_out_is_a_file", kCoordinator, {{"c.textproto", smoke}},
       {"train", "--config", "{d}/c.textproto", "--out", "{d}/c.textproto", "--in-process"},
       "{d}/c.textproto: --out is not a folder"},
      {"monitor_timeout_nan", kCoordinator, {}, {"monitor", "--once", "--timeout", "nan"}, "--timeout"},
      // A non-loopback address is TEST-NET-1 (192.0.2.1), on no interface of this machine: were
      // the check ever lost, the bind would fail rather than listen beyond loopback.
      {"dashboard_listen_host_name", kCoordinator, {}, {"dashboard", "--listen", "localhost:8416"},
       "--listen localhost:8416: "},
      {"dashboard_listen_no_port", kCoordinator, {}, {"dashboard", "--listen", "127.0.0.1"}, "--listen 127.0.0.1: "},
      {"dashboard_listen_port_above_65535", kCoordinator, {}, {"dashboard", "--listen", "127.0.0.1:70000"},
       "--listen 127.0.0.1:70000: "},
      {"dashboard_not_loopback_without_token", kCoordinator, {}, {"dashboard", "--listen", "192.0.2.1:0"},
       "--listen 192.0.2.1: "},
      {"dashboard_token_short", kCoordinator, {}, {"dashboard", "--listen", "192.0.2.1:0", "--token", "abc"},
       "--token: "},
      {"dashboard_runs_not_a_folder", kCoordinator, {{"c.textproto", "x"}},
       {"dashboard", "--runs", "{d}/c.textproto", "--listen", "127.0.0.1:0"}, "{d}/c.textproto: --runs"},
      {"dashboard_domain_999", kCoordinator, {}, {"dashboard", "--domain", "999"}, "--domain"},
      {"report_heldout_seed_negative", kCoordinator, {}, {"report", "--stage-dir", "{d}", "--heldout-seed", "-1"},
       "--heldout-seed"},

      // --- cgnp-worker flags ---
      {"serve_threads_100000", kWorker, {}, {"serve", "--threads", "100000"}, "--threads"},
      {"serve_threads_0", kWorker, {}, {"serve", "--threads", "0"}, "--threads"},
      {"serve_capacity_negative", kWorker, {}, {"serve", "--capacity", "-1"}, "--capacity"},
      {"eval_seed_negative", kWorker, {},
       {"eval", "--network", kNetwork, "--scenario",
        "{src}/configs/scenarios/smoke_goal_defending.textproto", "--seed", "-1"},
       "--seed"},
      {"eval_shots_0", kWorker, {},
       {"eval", "--network", kNetwork, "--scenario",
        "{src}/configs/scenarios/smoke_goal_defending.textproto", "--shots", "0"},
       "--shots", {}, "17976931348623157"},
      {"render_seed_twenty_digits", kWorker, {},
       {"render", "--network", kNetwork, "--scenario",
        "{src}/configs/scenarios/smoke_goal_defending.textproto", "--out", "{d}/p.svg", "--seed", kTwentyDigits},
       "--seed"},
      {"trace_executions_0", kWorker, {},
       {"trace", "--network", kNetwork, "--executions", "0"},
       "--executions", {}, "17976931348623157"},

      // --- DDS configs ---
      ServeDdsCase("dds_config_not_xml", "CycloneDDS please", "{d}/dds.xml:1:"),
      ServeDdsCase("dds_config_unclosed", "<CycloneDDS><Domain>", "{d}/dds.xml:1:"),
      ServeDdsCase("dds_config_wrong_root", "<Cyclone/>", "{d}/dds.xml: --dds-config"),
      ServeDdsCase("dds_config_not_utf8", "<CycloneDDS>\xff</CycloneDDS>", "{d}/dds.xml:1:13: not valid UTF-8"),
      {"dds_config_refused_by_cyclone", kWorker,
       {{"dds.xml", Replace(ReadAll(Source("configs/dds/loopback.xml")), "</General>", "<Bogus>1</Bogus></General>")}},
       {"serve", "--threads", "1", "--dds-config", "{d}/dds.xml"}, "{d}/dds.xml: --dds-config: Cyclone DDS cannot",
       {}, "", /*other_lines=*/true},
      {"dds_config_dev_zero", kWorker, {}, {"serve", "--dds-config", "/dev/zero"}, "/dev/zero: is a device"},
      {"dds_config_folder", kWorker, {}, {"serve", "--dds-config", "{d}"}, "{d}: is a folder"},
      {"dds_config_fifo", kWorker, {}, {"serve", "--dds-config", "{d}/fifo"}, "{d}/fifo: is a FIFO"},
      {"dds_config_missing", kWorker, {}, {"serve", "--dds-config", "{d}/none.xml"}, "{d}/none.xml: cannot open"},
      {"train_dds_config_not_xml", kCoordinator, {{"c.textproto", smoke}, {"dds.xml", "not xml"}},
       {"train", "--config", "{d}/c.textproto", "--out", "{d}/out", "--dds-config", "{d}/dds.xml"}, "{d}/dds.xml:1:"},
      {"train_dds_config_dev_zero", kCoordinator, {{"c.textproto", smoke}},
       {"train", "--config", "{d}/c.textproto", "--out", "{d}/out", "--dds-config", "/dev/zero"},
       "/dev/zero: is a device"},
      {"monitor_dds_config_wrong_root", kCoordinator, {{"dds.xml", "<html/>"}},
       {"monitor", "--once", "--timeout", "1", "--dds-config", "{d}/dds.xml"}, "{d}/dds.xml: --dds-config"},
  };
  // Cases that need a FIFO or a sparse file get it; the rest need nothing more.
  for (Case& c : cases) {
    bool fifo = false, huge = false;
    for (const std::string& a : c.args) {
      fifo = fifo || a == "{d}/fifo";
      huge = huge || a == "{d}/huge";
    }
    for (const auto& [name, content] : c.files) fifo = fifo || content.find("fifo") != std::string::npos;
    if (fifo) c.setup = MakeFifo;
    if (huge) c.setup = MakeSparse;
  }
  return cases;
}

struct Outcome {
  Result run;
  std::chrono::duration<double> seconds{};
  bool timed_out = false;
  std::string setup_error;
};

// Runs `program args` in `dir`, killing it past the time limit (with some slack, so that a
// hang is reported as one rather than stopping the whole table).
Outcome RunBounded(const std::string& program, const std::vector<std::string>& args, const fs::path& dir) {
  Outcome outcome;
  std::vector<std::string> argv = {program};
  argv.insert(argv.end(), args.begin(), args.end());
  const auto start = std::chrono::steady_clock::now();
  cgnp::ChildProcess child(argv, cgnp::ChildOptions{.stdout_path = (dir / "stdout").string(),
                                                    .stderr_path = (dir / "stderr").string()});
  std::optional<int> status = child.WaitUntil(start + kCaseTimeLimit + std::chrono::seconds(2));
  if (!status) {
    outcome.timed_out = true;
    status = child.Stop(std::chrono::steady_clock::now() + std::chrono::seconds(1));
  }
  outcome.seconds = std::chrono::steady_clock::now() - start;
  outcome.run.status = *status;
  outcome.run.out = ReadAll(dir / "stdout");
  outcome.run.err = ReadAll(dir / "stderr");
  return outcome;
}

TEST(MalformedInputTest, EveryMalformedInputIsAnInputErrorNamingTheFile) {
  const std::vector<Case> cases = Cases();
  ASSERT_GE(cases.size(), 60u);
  TempDir root;
  const std::string src = Source("");
  auto expand = [&](const std::string& text, const fs::path& dir) {
    return Replace(Replace(text, "{d}", dir.string()), "{src}/", src.back() == '/' ? src : src + "/");
  };

  std::vector<Outcome> outcomes(cases.size());
  std::vector<fs::path> dirs(cases.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next++) < cases.size();) {
      const Case& c = cases[i];
      dirs[i] = root.path() / c.name;
      fs::create_directories(dirs[i] / "run");
      try {
        for (const auto& [name, content] : c.files) WriteAll(dirs[i] / name, expand(content, dirs[i]));
        if (c.setup) c.setup(dirs[i]);
      } catch (const std::exception& e) {
        outcomes[i].setup_error = e.what();
        continue;
      }
      std::vector<std::string> args;
      for (const std::string& a : c.args) args.push_back(expand(a, dirs[i]));
      outcomes[i] = RunBounded(c.program, args, dirs[i] / "run");
    }
  };
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) threads.emplace_back(work);
  for (std::thread& t : threads) t.join();
  const std::chrono::duration<double> total = std::chrono::steady_clock::now() - start;

  double slowest = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const Outcome& o = outcomes[i];
    SCOPED_TRACE("case " + c.name);
    ASSERT_EQ(o.setup_error, "");
    EXPECT_FALSE(o.timed_out) << "hung; stderr: " << o.run.err;
    EXPECT_LT(o.seconds.count(), std::chrono::duration<double>(kCaseTimeLimit).count());
    if (c.other_lines) {
      EXPECT_EQ(o.run.status, 2) << o.run.err;
      EXPECT_NE(o.run.err.find(expand(c.expect, dirs[i])), std::string::npos) << o.run.err;
    } else {
      EXPECT_TRUE(IsInputError(o.run, expand(c.expect, dirs[i])));
    }
    if (!c.refuse.empty()) {
      EXPECT_EQ(o.run.err.find(c.refuse), std::string::npos) << o.run.err;
    }
    slowest = std::max(slowest, o.seconds.count());
    if (std::getenv("CGNP_TEST_VERBOSE")) std::printf("%-40s %5.2f s  %s", c.name.c_str(), o.seconds.count(), o.run.err.c_str());
  }
  std::printf("%zu malformed inputs in %.1f s (slowest %.2f s)\n", cases.size(), total.count(), slowest);
}

}  // namespace
