// Tests of the cgnp-worker command line: the real binary (CGNP_WORKER_BIN) is run as a child
// process, its stdout, stderr and exit status checked. Every test works in a fresh temporary
// folder that is removed at the end.
#include <stdlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command_runner.h"

namespace {

namespace fs = std::filesystem;
using namespace cgnp::testing;

std::string Thesis(const std::string& name) { return Source("configs/thesis/" + name + ".xml"); }

const std::string kExample = "configs/examples/cgnp_example.textproto";

// The first half of `text`: a file cut off in the middle.
std::string FirstHalf(const std::string& text) { return text.substr(0, text.size() / 2); }

// An input error naming `file` and a line: "file:LINE:".
::testing::AssertionResult IsInputErrorWithLine(const Result& run, const std::string& file) {
  if (auto clean = FailedCleanly(run); !clean) return clean;
  const std::string prefix = file + ":";
  const auto at = run.err.find(prefix);
  size_t end = at == std::string::npos ? at : at + prefix.size();
  while (end != std::string::npos && end < run.err.size() && std::isdigit(static_cast<unsigned char>(run.err[end])))
    ++end;
  if (at == std::string::npos || end == at + prefix.size() || end >= run.err.size() || run.err[end] != ':')
    return ::testing::AssertionFailure() << "stderr does not contain '" << prefix << "LINE:': " << run.err;
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult Mentions(const Result& run, const std::string& text) {
  if (run.err.find(text) == std::string::npos)
    return ::testing::AssertionFailure() << "stderr does not mention '" << text << "': " << run.err;
  return ::testing::AssertionSuccess();
}

// --- Fixtures ----------------------------------------------------------------------------

class CliTest : public ::testing::Test {
 protected:
  Result Worker(const std::vector<std::string>& args) { return RunCommand(CGNP_WORKER_BIN, args, dir_.path()); }

  // Writes `text` to `name` in the temporary folder; returns its path.
  std::string Write(const std::string& name, const std::string& text) {
    const fs::path path = dir_.path() / name;
    WriteAll(path, text);
    return path.string();
  }
  std::string TempPath(const std::string& name) const { return (dir_.path() / name).string(); }

  // `describe` of a network written from `text`.
  Result DescribeText(const std::string& name, const std::string& text) {
    return Worker({"describe", "--network", Write(name, text)});
  }

  // `decode` of appendix A with a genome written from `genome`.
  Result DecodeAppendixA(const std::string& genome_file, const std::string& genome) {
    return Worker({"decode", "--network", Thesis("appendix_a_target_pursuit"), "--genome", Write(genome_file, genome)});
  }

  nlohmann::json Describe(const std::string& network) {
    const Result run = Worker({"describe", "--network", network});
    EXPECT_TRUE(Succeeded(run));
    return nlohmann::json::parse(run.out);
  }

  TempDir dir_;
};

// Each thesis appendix file, by name: appendix_a_target_pursuit, ...
class CliThesisFileTest : public CliTest, public ::testing::WithParamInterface<std::string> {
 protected:
  std::string Xml() const { return Thesis(GetParam()); }

  // Converts the XML file with --inline to a.textproto in the temporary folder.
  std::string ConvertedXml() {
    const std::string a = TempPath("a.textproto");
    const Result run = Worker({"convert", "--network", Xml(), "--out", a, "--inline"});
    EXPECT_TRUE(Succeeded(run));
    EXPECT_EQ(run.out, "");
    return a;
  }

  // A trace long enough to pass every layer, with every variable the files read set.
  Result Trace(const std::string& network) {
    return Worker({"trace", "--network", network, "--executions", "50",
                   "--set", "AbsTargetAngle=100", "--set", "TargetAngle=-100", "--set", "TargetDistance=300",
                   "--set", "LeftGoalInterceptDistance=2000", "--set", "RobotLeftGoalInterceptAbsAngle=90",
                   "--set", "RobotLeftGoalDistance=200", "--set", "AbsRobotNorthAngle=150"});
  }
};

INSTANTIATE_TEST_SUITE_P(Appendices, CliThesisFileTest,
                         ::testing::Values("appendix_a_target_pursuit", "appendix_b_target_rotation",
                                           "appendix_c_goal_defending", "appendix_d_goal_keeper"),
                         [](const auto& info) { return info.param; });

// --- trace -------------------------------------------------------------------------------

TEST_F(CliTest, TraceOfTheExampleMatchesTheThesisTablesByteForByte) {
  const std::string expected = ReadAll(Source("tests/data/cgnp_example_trace.csv"));
  ASSERT_EQ(std::count(expected.begin(), expected.end(), '\n'), 37);  // header + 36 rows
  ASSERT_EQ(expected.find('\r'), std::string::npos);
  ASSERT_EQ(expected.back(), '\n');
  ASSERT_EQ(expected.substr(0, expected.find('\n')), "execution,step,action,layer,node,re,time");

  const Result run = Worker({"trace", "--network", Source(kExample), "--executions", "6"});
  ASSERT_TRUE(Succeeded(run));
  EXPECT_EQ(run.out, expected);
}

// --- describe ----------------------------------------------------------------------------

TEST_P(CliThesisFileTest, DescribeSucceedsAndItsCountsMatchItsArrays) {
  const nlohmann::json json = Describe(Xml());
  ASSERT_TRUE(json["nodes"].is_array());
  ASSERT_TRUE(json["genes"].is_array());
  EXPECT_EQ(json["node_count"], json["nodes"].size());
  EXPECT_EQ(json["gene_count"], json["genes"].size());
  ASSERT_TRUE(json["solution_space"].is_string());
  const std::string space = json["solution_space"];
  ASSERT_FALSE(space.empty());
  EXPECT_TRUE(std::all_of(space.begin(), space.end(), [](unsigned char c) { return std::isdigit(c); })) << space;
  // A number of d digits has a log10 in [d - 1, d).
  const double log10 = json["solution_space_log10"];
  EXPECT_GE(log10, static_cast<double>(space.size()) - 1 - 1e-9) << space;
  EXPECT_LT(log10, static_cast<double>(space.size()) + 1e-9) << space;
}

TEST_F(CliTest, DescribeOfAppendixACountsThreeNodesThreeGenesAnd724362Genomes) {
  const nlohmann::json json = Describe(Thesis("appendix_a_target_pursuit"));
  EXPECT_EQ(json["node_count"], 3);
  EXPECT_EQ(json["nodes"].size(), 3u);
  EXPECT_EQ(json["gene_count"], 3);
  EXPECT_EQ(json["genes"].size(), 3u);
  EXPECT_EQ(json["solution_space"], "724362");  // 2 comparisons * 181 compares * 2001 speeds
}

TEST_F(CliTest, DescribeOfAppendixDCountsAll33NestedNodes) {
  const nlohmann::json json = Describe(Thesis("appendix_d_goal_keeper"));
  EXPECT_EQ(json["node_count"], 33);
  EXPECT_EQ(json["nodes"].size(), 33u);
}

// --- convert -----------------------------------------------------------------------------

TEST_P(CliThesisFileTest, ConvertingTheConvertedFileAgainGivesTheSameBytes) {
  const std::string a = ConvertedXml();
  const std::string b = TempPath("b.textproto");
  ASSERT_TRUE(Succeeded(Worker({"convert", "--network", a, "--out", b})));
  const std::string text = ReadAll(a);
  EXPECT_FALSE(text.empty());
  EXPECT_EQ(ReadAll(b), text);
}

TEST_P(CliThesisFileTest, ConvertToStdoutPrintsWhatItWritesToAFile) {
  const std::string a = ConvertedXml();
  const Result run = Worker({"convert", "--network", Xml(), "--out", "-", "--inline"});
  ASSERT_TRUE(Succeeded(run));
  EXPECT_EQ(run.out, ReadAll(a));
}

TEST_P(CliThesisFileTest, TraceOfTheConvertedFileEqualsTraceOfTheXml) {
  const Result xml = Trace(Xml());
  ASSERT_TRUE(Succeeded(xml));
  EXPECT_EQ(xml.out.substr(0, xml.out.find('\n')), "execution,step,action,layer,node,re,time");
  EXPECT_GT(std::count(xml.out.begin(), xml.out.end(), '\n'), 50);
  const Result converted = Trace(ConvertedXml());
  ASSERT_TRUE(Succeeded(converted));
  EXPECT_EQ(converted.out, xml.out);
}

TEST_P(CliThesisFileTest, DescribeOfTheConvertedFileEqualsDescribeOfTheXml) {
  const Result xml = Worker({"describe", "--network", Xml()});
  ASSERT_TRUE(Succeeded(xml));
  const Result converted = Worker({"describe", "--network", ConvertedXml()});
  ASSERT_TRUE(Succeeded(converted));
  EXPECT_EQ(converted.out, xml.out);
}

// --- encode and decode -------------------------------------------------------------------

TEST_P(CliThesisFileTest, EncodePrintsOneLinePerGene) {
  const Result run = Worker({"encode", "--network", Xml()});
  ASSERT_TRUE(Succeeded(run));
  EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), Describe(Xml())["gene_count"].get<long>());
}

TEST_P(CliThesisFileTest, DecodeOfTheEncodedGenomeGivesTheConvertedText) {
  const std::string a = ConvertedXml();
  const Result encode = Worker({"encode", "--network", a});
  ASSERT_TRUE(Succeeded(encode));
  const std::string genome = Write("genome.txt", encode.out);
  const Result decode = Worker({"decode", "--network", a, "--genome", genome});
  ASSERT_TRUE(Succeeded(decode));
  const Result convert = Worker({"convert", "--network", a, "--out", "-", "--inline"});
  ASSERT_TRUE(Succeeded(convert));
  EXPECT_EQ(decode.out, convert.out);
}

// --- Malformed text-format networks ------------------------------------------------------

TEST_F(CliTest, TruncatedTextNetworkIsAnErrorWithItsLine) {
  const std::string file = Write("truncated.textproto", FirstHalf(ReadAll(Source(kExample))));
  EXPECT_TRUE(IsInputErrorWithLine(Worker({"trace", "--network", file}), file));
}

TEST_F(CliTest, UnknownFieldIsAnErrorAtItsLine) {
  const Result run = DescribeText("unknown_field.textproto",
                               "name: \"x\"\n"
                               "no_such_field: 1\n"
                               "nodes { connections: 0 set_wheels {} }\n");
  EXPECT_TRUE(IsInputError(run, TempPath("unknown_field.textproto"), ":2:"));
  EXPECT_TRUE(Mentions(run, "no_such_field"));
}

TEST_F(CliTest, UnknownIfStatementVariableIsAnErrorAtItsNode) {
  const Result run = DescribeText("unknown_variable.textproto",
                               "nodes { connections: 1 set_wheels {} }\n"
                               "nodes { connections: [0, 1] if_statement { variable: \"NoSuchVariable\" } }\n");
  EXPECT_TRUE(IsInputError(run, TempPath("unknown_variable.textproto"), ": nodes[1].if_statement.variable"));
  EXPECT_TRUE(Mentions(run, "NoSuchVariable"));
}

TEST_F(CliTest, ErrorInANestedNetworkNamesTheNestedPath) {
  const Result run = DescribeText("nested.textproto",
                               "nodes { connections: 0 network { inline {\n"
                               "  nodes { connections: 1 set_wheels {} }\n"
                               "  nodes { connections: [0, 1] if_statement { variable: \"NoSuchVariable\" } }\n"
                               "} } }\n");
  EXPECT_TRUE(IsInputError(run, TempPath("nested.textproto"),
                           ": nodes[0].network.inline.nodes[1].if_statement.variable"));
}

TEST_F(CliTest, ConnectionOutOfRangeIsAnErrorAtItsNode) {
  const Result run = DescribeText("connection.textproto",
                               "nodes { connections: [1, 2] if_statement { variable: \"TargetAngle\" } }\n"
                               "nodes { connections: 0 set_wheels {} }\n");
  EXPECT_TRUE(IsInputError(run, TempPath("connection.textproto"), ": nodes[0].connections[1]"));
}

TEST_F(CliTest, NodeWithoutTypeIsAnErrorAtItsNode) {
  const Result run = DescribeText("no_type.textproto",
                               "nodes { connections: 1 set_wheels {} }\n"
                               "nodes { name: \"typeless\" connections: 0 }\n");
  EXPECT_TRUE(IsInputError(run, TempPath("no_type.textproto"), ": nodes[1]: "));
}

TEST_F(CliTest, NanWheelSpeedIsAnErrorAtItsNode) {
  const Result run = DescribeText("nan_speed.textproto",
                               "nodes { connections: 0 set_wheels { speed_left: nan speed_right: 0.5 } }\n");
  EXPECT_TRUE(IsInputError(run, TempPath("nan_speed.textproto"), ": nodes[0].set_wheels.speed_left"));
}

std::string NetworkWithTimeCost(const std::string& cost) {
  return "nodes { connections: 0 time_cost: " + cost + " set_wheels {} }\n";
}

TEST_F(CliTest, NegativeTimeCostIsAnErrorAtItsNode) {
  const Result run = DescribeText("negative_cost.textproto", NetworkWithTimeCost("-0.5"));
  EXPECT_TRUE(IsInputError(run, TempPath("negative_cost.textproto"), ": nodes[0].time_cost"));
}

TEST_F(CliTest, TimeCostAboveOneIsAnErrorAtItsNode) {
  const Result run = DescribeText("big_cost.textproto", NetworkWithTimeCost("1.5"));
  EXPECT_TRUE(IsInputError(run, TempPath("big_cost.textproto"), ": nodes[0].time_cost"));
}

TEST_F(CliTest, ConvertOfAMalformedNetworkWritesNoOutputFile) {
  const std::string out = TempPath("out.textproto");
  const Result run = Worker({"convert", "--network", Write("bad.textproto", NetworkWithTimeCost("1.5")), "--out", out});
  EXPECT_TRUE(IsInputError(run, TempPath("bad.textproto"), ": nodes[0].time_cost"));
  EXPECT_FALSE(fs::exists(out));
}

// --- Malformed thesis XML ----------------------------------------------------------------

TEST_F(CliTest, TruncatedXmlIsAnErrorWithItsLine) {
  const std::string file = Write("truncated.xml", FirstHalf(ReadAll(Thesis("appendix_a_target_pursuit"))));
  EXPECT_TRUE(IsInputErrorWithLine(Worker({"describe", "--network", file}), file));
}

TEST_F(CliTest, UnknownXmlElementIsAnErrorAtItsLine) {
  std::string xml = ReadAll(Thesis("appendix_a_target_pursuit"));
  const std::string element = "<GNP_Robot_SetWheels";  // the second node, on line 4
  ASSERT_NE(xml.find(element), std::string::npos);
  xml.replace(xml.find(element), element.size(), "<GNP_Robot_NoSuchNode");
  const Result run = DescribeText("unknown_element.xml", xml);
  EXPECT_TRUE(IsInputError(run, TempPath("unknown_element.xml"), ":4:"));
  EXPECT_TRUE(Mentions(run, "GNP_Robot_NoSuchNode"));
}

// --- Malformed genomes (appendix A: comparison, compare, speed) --------------------------

TEST_F(CliTest, GenomeWithTheWrongGeneCountIsAnErrorNamingTheGenomeFile) {
  EXPECT_TRUE(IsInputError(DecodeAppendixA("short.genome", "1\n81\n"), TempPath("short.genome")));
  EXPECT_TRUE(IsInputError(DecodeAppendixA("long.genome", "1\n81\n0.5\n0.5\n"), TempPath("long.genome")));
}

TEST_F(CliTest, NanGeneIsAnErrorAtItsLine) {
  EXPECT_TRUE(IsInputError(DecodeAppendixA("nan.genome", "1\nnan\n0.5\n"), TempPath("nan.genome"), ":2:"));
}

TEST_F(CliTest, GeneOutsideItsAlleleSetIsAnErrorNamingTheGenomeFileAndTheGene) {
  const Result run = DecodeAppendixA("speed.genome", "1\n81\n2\n");  // speeds lie in [-1, 1]
  EXPECT_TRUE(IsInputError(run, TempPath("speed.genome")));
  EXPECT_TRUE(Mentions(run, "nodes[1].speed"));
}

TEST_F(CliTest, AValidGenomeForAppendixADecodes) {  // the errors above are about the values
  EXPECT_TRUE(Succeeded(DecodeAppendixA("good.genome", "1, 81 # comment\n-0.25\n")));
}

// --- Missing files and bad command lines -------------------------------------------------

TEST_F(CliTest, MissingNetworkFileIsAnErrorNamingIt) {
  const std::string missing = TempPath("no_such_network.textproto");
  EXPECT_TRUE(IsInputError(Worker({"describe", "--network", missing}), missing));
}

TEST_F(CliTest, MissingGenomeFileIsAnErrorNamingIt) {
  const std::string missing = TempPath("no_such.genome");
  EXPECT_TRUE(IsInputError(
      Worker({"decode", "--network", Thesis("appendix_a_target_pursuit"), "--genome", missing}), missing));
}

TEST_F(CliTest, UnknownOptionIsAUsageErrorWithStatus2) {
  const Result run = Worker({"trace", "--network", Source(kExample), "--no-such-option"});
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_TRUE(Mentions(run, "--no-such-option"));
}

}  // namespace

// --- eval --------------------------------------------------------------------------------

namespace cgnp {
namespace {

class EvalCliTest : public CliTest {
 protected:
  Result Eval(const std::string& network, const std::string& scenario, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"eval", "--network", Source(network), "--scenario", Source(scenario)};
    args.insert(args.end(), extra.begin(), extra.end());
    return Worker(args);
  }
};

TEST_F(EvalCliTest, EachScenarioPrintsFitnessAndItsMetrics) {
  struct Case { const char* network; const char* scenario; std::vector<const char*> metrics; };
  for (const Case& c : {Case{"configs/networks/pong_keeper.textproto", "configs/scenarios/goal_defending.textproto",
                             {"shots", "saves", "goals", "save_rate"}},
                        Case{"configs/networks/pong_keeper.textproto", "configs/scenarios/goal_keeper.textproto",
                             {"shots", "saves", "goals", "save_rate", "timeouts", "displacements", "recoveries",
                              "time_in_front_s"}},
                        Case{"configs/thesis/appendix_a_target_pursuit.xml", "configs/scenarios/target_pursuit.textproto",
                             {"runs", "reached"}},
                        Case{"configs/thesis/appendix_b_target_rotation.xml",
                             "configs/scenarios/target_rotation.textproto", {"final_abs_angle_deg_mean"}}}) {
    const bool shots = std::string(c.scenario).find("goal") != std::string::npos;
    const Result run = Eval(c.network, c.scenario, shots ? std::vector<std::string>{"--shots", "50"}
                                                         : std::vector<std::string>{});
    ASSERT_TRUE(Succeeded(run)) << c.scenario;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    EXPECT_TRUE(j["fitness"].is_number()) << c.scenario;
    for (const char* m : c.metrics) EXPECT_TRUE(j["metrics"].contains(m)) << c.scenario << " " << m;
  }
}

TEST_F(EvalCliTest, TheSameCommandPrintsTheSameBytesAndAnotherSeedOtherShots) {
  const char* network = "configs/networks/still_keeper.textproto";
  const char* scenario = "configs/scenarios/goal_defending.textproto";
  const Result a = Eval(network, scenario, {"--shots", "100", "--seed", "3"});
  const Result b = Eval(network, scenario, {"--shots", "100", "--seed", "3"});
  const Result c = Eval(network, scenario, {"--shots", "100", "--seed", "4"});
  ASSERT_TRUE(Succeeded(a));
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
}

TEST_F(EvalCliTest, ShotsOnAScenarioWithoutShotsIsAnError) {
  const Result run = Eval("configs/thesis/appendix_a_target_pursuit.xml", "configs/scenarios/target_pursuit.textproto",
                          {"--shots", "10"});
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_TRUE(Mentions(run, "target_pursuit.textproto"));
}

TEST_F(EvalCliTest, AnOutOfRangeScenarioSettingIsAnErrorNamingTheField) {
  const std::string bad = Write("bad.textproto", "goal_defending { shots: -3 }\n");
  const Result run = Worker({"eval", "--network", Source("configs/networks/still_keeper.textproto"), "--scenario", bad});
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(Mentions(run, "bad.textproto: goal_defending.shots"));
}

// --- calibrate ---------------------------------------------------------------------------

// A calibration small enough for seconds: one seed, a few shots, one pursuit start and ball.
class CalibrateCliTest : public CliTest {
 protected:
  Result Calibrate(std::vector<std::string> extra) {
    std::vector<std::string> args = {"calibrate", "--seeds", "5000001", "--shots", "4", "--threads", "2",
                                     "--pursuit", "columns: 1 rows: 1 headings: 1 ball_positions: 1",
                                     "--configs", Source("configs")};
    args.insert(args.end(), extra.begin(), extra.end());
    return Worker(args);
  }
};

TEST_F(CalibrateCliTest, JsonHasEveryNetworkBesideTheThesisAndTheSameBytesTwice) {
  const Result a = Calibrate({"--json"});
  ASSERT_TRUE(Succeeded(a));
  const nlohmann::json j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["seeds"], nlohmann::json::array({5000001}));
  std::vector<std::string> names;
  for (const auto& row : j["rows"]) {
    names.push_back(row["network"]);
    EXPECT_TRUE(row["mean"].is_number()) << row["network"];
    EXPECT_EQ(row["per_seed"].size(), 1u) << row["network"];
    EXPECT_FALSE(row["thesis"].get<std::string>().empty()) << row["network"];
  }
  EXPECT_EQ(names, (std::vector<std::string>{"fuzzy engine alone", "Appendix A (pursuit)", "fuzzy / Appendix A",
                                             "Appendix B (rotation)", "Appendix C (defending)", "Appendix D as saved",
                                             "Appendix D with targets", "Appendix D reduced"}));
  EXPECT_EQ(Calibrate({"--json"}).out, a.out);
}

TEST_F(CalibrateCliTest, TableHasARowPerNetworkAndAPlatformOverrideChangesTheFigures) {
  const Result plain = Calibrate({"--only", "Appendix D reduced"});
  ASSERT_TRUE(Succeeded(plain));
  EXPECT_NE(plain.out.find("| network | measure | ours (mean) |"), std::string::npos) << plain.out;
  EXPECT_NE(plain.out.find("| Appendix D reduced | save_rate |"), std::string::npos) << plain.out;
  // Appendix B's rotation fitness is continuous: any change of the drive shows in it.
  const Result slow = Calibrate({"--only", "Appendix B", "--json", "--platform", "robot_acceleration_mm_s2: 6000"});
  const Result set = Calibrate({"--only", "Appendix B", "--json"});
  ASSERT_TRUE(Succeeded(slow));
  ASSERT_TRUE(Succeeded(set));
  EXPECT_NE(nlohmann::json::parse(slow.out)["rows"], nlohmann::json::parse(set.out)["rows"]);
  // 0 is a value of an override too (an `optional` field), not "the scenario's own".
  const Result undamped = Calibrate({"--only", "Appendix B", "--json", "--platform", "angular_damping: 0"});
  ASSERT_TRUE(Succeeded(undamped));
  EXPECT_NE(nlohmann::json::parse(undamped.out)["rows"], nlohmann::json::parse(set.out)["rows"]);
}

TEST_F(CalibrateCliTest, ABadPlatformIsAnInputErrorNamingTheFlag) {
  for (const char* bad : {"robot_acceleration: 1", "robot_acceleration_mm_s2: -5", "robot_mass_kg: x"}) {
    const Result run = Calibrate({"--platform", bad});
    EXPECT_EQ(run.status, 2) << bad;
    EXPECT_EQ(run.out, "") << bad;
    EXPECT_TRUE(Mentions(run, "--platform")) << bad;
  }
}

TEST_F(CliTest, ServeRefusesAWorkerIdThatWouldReadOtherWorkersTasks) {
  // A partition wildcard in the id would match every worker's task partition.
  for (const char* id : {"w*", "w?", "w[1]", "w\\1"}) {
    const Result run = Worker({"serve", "--worker-id", id, "--domain", "150", "--dds-config",
                               Source("configs/dds/loopback.xml")});
    EXPECT_TRUE(FailedCleanly(run)) << id;
    EXPECT_TRUE(Mentions(run, "--worker-id")) << id;
  }
}

}  // namespace
}  // namespace cgnp
