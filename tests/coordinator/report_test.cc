// Tests of `cgnp-coordinator report`: a tiny Goal Defending stage is trained by the real
// coordinator (CGNP_COORDINATOR_BIN, --preset tiny --in-process) into a fresh temporary
// folder, `report --stage-dir` and `report --pipeline-dir` are run on it as real processes,
// and what they write is read back: the fitness pictures, the network's DOT, the held-out
// evaluation, the reports. Unit tests of the DOT writer and the CSV reader follow.
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include "cgnp/network_io.h"
#include "command_runner.h"
#include "report/fitness_plot.h"
#include "report/network_dot.h"
#include "report/pipeline_report.h"
#include "util/input_error.h"

namespace {

namespace fs = std::filesystem;

using cgnp::testing::IsInputError;
using cgnp::testing::ReadAll;
using cgnp::testing::Result;
using cgnp::testing::Source;
using cgnp::testing::Succeeded;
using cgnp::testing::TempDir;
using cgnp::testing::WriteAll;

const std::string kDefendingConfig = Source("configs/stages/defending.textproto");

Result Coordinator(const std::vector<std::string>& args, const fs::path& dir) {
  return cgnp::testing::RunCommand(CGNP_COORDINATOR_BIN, args, dir);
}

// Training logs on stderr: only the status counts.
::testing::AssertionResult Trained(const Result& run) {
  if (run.status != 0) return ::testing::AssertionFailure() << "exit status " << run.status << ", stderr: " << run.err;
  return ::testing::AssertionSuccess();
}

// A PNG's size from its IHDR chunk; {0, 0} when it is no PNG.
std::pair<int, int> PngSize(const std::string& bytes) {
  static const std::string kSignature = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 24 || bytes.compare(0, 8, kSignature) != 0 || bytes.compare(12, 4, "IHDR") != 0) return {0, 0};
  auto be32 = [&](size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) | (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) | static_cast<unsigned char>(bytes[at + 3]);
  };
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

int Count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

// The line of `text` that starts with `prefix`; "" when none does.
std::string LineStartingWith(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) return line;
  return "";
}

// A Markdown table row's cells, trimmed: "| a | b |" gives {"a", "b"}.
std::vector<std::string> Cells(const std::string& row) {
  std::vector<std::string> cells;
  std::istringstream in(row.rfind("|", 0) == 0 ? row.substr(1) : row);
  for (std::string cell; std::getline(in, cell, '|');) {
    const size_t first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  return cells;
}

// Whether `text` is `before`, a decimal number ("99.5"), then `after`.
bool DecimalBetween(const std::string& text, const std::string& before, const std::string& after) {
  if (text.size() <= before.size() + after.size() || text.rfind(before, 0) != 0 || !text.ends_with(after)) return false;
  const std::string number = text.substr(before.size(), text.size() - before.size() - after.size());
  return number.find_first_not_of("0123456789.") == std::string::npos;
}

// The trained network's held-out save rate in percent as the thesis's rule counts it (every
// touched shot a save), from a strict stage's heldout.json of 1000 shots.
double ThesisRulePercent(const std::string& heldout_json) {
  const nlohmann::json trained = nlohmann::json::parse(heldout_json).at("trained");
  return (trained.at("saves").get<double>() + trained.at("touched_then_scored").get<double>()) / 10;
}

// A save-rate target's verdict as the pipeline report words it: "yes (+0.4 points)" or
// "no: 0.6 points short (6 more saves of 1000)".
bool IsSaveRateVerdict(const std::string& cell) {
  if (DecimalBetween(cell, "yes (+", " points)")) return true;
  const size_t split = cell.find(" points short (");
  return split != std::string::npos && DecimalBetween(cell.substr(0, split), "no: ", "") &&
         DecimalBetween(cell.substr(split), " points short (", " more saves of 1000)");
}

// The attributes of node `id` in a DOT text: what stands between "[" and "];" on the line
// that declares it ("  n6 [label=..., style=dashed];"); "" when no line does.
std::string DotNodeAttributes(const std::string& dot, const std::string& id) {
  std::istringstream in(dot);
  for (std::string line; std::getline(in, line);) {
    const std::string declared = line.substr(std::min(line.find_first_not_of(" \t"), line.size()));
    if (declared.rfind(id + " [", 0) == 0 && declared.ends_with("];"))
      return declared.substr(id.size() + 2, declared.size() - id.size() - 4);
  }
  return "";
}

// Every connection of the network and its nested networks.
int Connections(const cgnp::Network& network) {
  int n = 0;
  for (int i = 0; i < network.size(); ++i) {
    n += static_cast<int>(network.node(i).common.connections.size());
    if (const cgnp::Network* nested = network.node(i).nested()) n += Connections(*nested);
  }
  return n;
}

bool DotOnPath() { return cgnp::report::DotAvailable(); }

// --- A trained stage, reported -----------------------------------------------------------

// One tiny Goal Defending training (about a second) and its stage report, for every test of
// the suite; gtest_discover_tests runs each test in a process of its own, so each builds
// its own folder.
class StageReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    stage_ = (dir_->path() / "defending").string();
    train_ = Coordinator({"train", "--config", kDefendingConfig, "--preset", "tiny", "--in-process", "--threads", "2",
                          "--out", stage_},
                         dir_->path());
    if (train_.status == 0) report_ = Coordinator({"report", "--stage-dir", stage_}, dir_->path());
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override {
    ASSERT_TRUE(Trained(train_)) << "training the tiny stage";
    ASSERT_TRUE(Succeeded(report_)) << "report --stage-dir";
  }

  static std::string File(const std::string& name) { return stage_ + "/" + name; }
  static int CsvRows() {
    const std::string csv = ReadAll(File("generations.csv"));
    return Count(csv, "\n") - 1;
  }

  static TempDir* dir_;
  static std::string stage_;
  static Result train_, report_;
};

TempDir* StageReportTest::dir_ = nullptr;
std::string StageReportTest::stage_;
Result StageReportTest::train_, StageReportTest::report_;

TEST_F(StageReportTest, WritesEveryFileAndNamesTheReport) {
  for (const char* name : {"fitness.png", "fitness.svg", "network.dot", "episode.png", "heldout.json", "report.md"})
    EXPECT_TRUE(fs::is_regular_file(File(name))) << name;
  EXPECT_EQ(fs::is_regular_file(File("network.svg")), DotOnPath());
  EXPECT_NE(report_.out.find(stage_ + "/report.md"), std::string::npos) << report_.out;
  // Nothing half-written is left behind.
  for (const auto& entry : fs::directory_iterator(stage_))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(StageReportTest, FitnessPngHasThePlotsSize) {
  const auto [width, height] = PngSize(ReadAll(File("fitness.png")));
  EXPECT_EQ(width, cgnp::report::kFitnessPlotWidth);
  EXPECT_EQ(height, cgnp::report::kFitnessPlotHeight);
}

TEST_F(StageReportTest, FitnessSvgHasMaxAndMeanWithOnePointPerRow) {
  pugi::xml_document svg;
  ASSERT_TRUE(svg.load_file(File("fitness.svg").c_str())) << "fitness.svg is not XML";
  const int rows = CsvRows();
  ASSERT_GE(rows, 3);   // generations 0 and 1, one hill-climbing round
  int series = 0;
  for (const char* name : {"max", "mean"}) {
    const std::string query = std::string("//polyline[@class='") + name + "']";
    const pugi::xpath_node_set found = svg.select_nodes(query.c_str());
    ASSERT_EQ(found.size(), 1u) << name;
    std::stringstream points(found.first().node().attribute("points").value());
    std::string point;
    int n = 0;
    while (points >> point) {
      EXPECT_NE(point.find(','), std::string::npos) << point;
      ++n;
    }
    EXPECT_EQ(n, rows) << name;
    ++series;
  }
  EXPECT_EQ(series, 2);
  const std::string text = ReadAll(File("fitness.svg"));
  for (const char* label : {"fitness", "generation", "maximum", "mean", "hill climbing", "Figure 7.16"})
    EXPECT_NE(text.find(label), std::string::npos) << label;
}

TEST_F(StageReportTest, NetworkDotHasAnEdgePerConnectionAndTheValues) {
  const std::string dot = ReadAll(File("network.dot"));
  EXPECT_EQ(dot.rfind("digraph", 0), 0u) << dot.substr(0, 40);
  EXPECT_EQ(Count(dot, "{"), Count(dot, "}"));
  const auto network = cgnp::LoadNetwork(File("best.textproto"));
  EXPECT_EQ(Count(dot, "class=\"connection\""), Connections(*network));
  const cgnp::pb::Network proto = cgnp::NetworkToProto(*network, true);
  int judgements = 0;
  for (const cgnp::pb::Node& node : proto.nodes()) {
    if (!node.has_if_statement()) continue;
    const auto& s = node.if_statement();
    char compare[32];
    std::snprintf(compare, sizeof compare, "%.6g", s.compare());
    const std::string label =
        s.variable() + (s.comparison() == cgnp::pb::IfStatement::GREATER ? " > " : " < ") + compare;
    EXPECT_NE(dot.find(label), std::string::npos) << label;
    ++judgements;
  }
  EXPECT_EQ(judgements, 4);   // the Goal Defending template's four judgements
  EXPECT_EQ(Count(dot, "label=\"true\""), judgements);
  EXPECT_EQ(Count(dot, "label=\"false\""), judgements);
  EXPECT_NE(dot.find("SetWheels, straight"), std::string::npos);
  if (DotOnPath()) {
    pugi::xml_document svg;
    EXPECT_TRUE(svg.load_file(File("network.svg").c_str())) << "network.svg is not XML";
  }
}

TEST_F(StageReportTest, EpisodePngIsTheFieldPicture) {
  const auto [width, height] = PngSize(ReadAll(File("episode.png")));
  EXPECT_EQ(width, 1100);
  EXPECT_EQ(height, 880);
}

TEST_F(StageReportTest, HeldoutSetsTheTrainedKeeperBesideTheReferencesOn1000Shots) {
  const nlohmann::json h = nlohmann::json::parse(ReadAll(File("heldout.json")));
  EXPECT_EQ(h.at("shots"), 1000);
  EXPECT_EQ(h.at("seed"), 1000003);
  for (const char* key : {"trained", "pong_keeper", "still_keeper"}) {
    ASSERT_TRUE(h.contains(key)) << key;
    const nlohmann::json& r = h.at(key);
    for (const char* metric : {"fitness", "save_rate", "saves", "goals", "timeouts", "shots"})
      EXPECT_TRUE(r.contains(metric)) << key << "." << metric;
    EXPECT_EQ(r.at("shots"), 1000) << key;
    EXPECT_EQ(r.at("saves").get<double>() + r.at("goals").get<double>() + r.at("timeouts").get<double>(), 1000)
        << key;
  }
  EXPECT_GT(h["pong_keeper"]["save_rate"].get<double>(), h["still_keeper"]["save_rate"].get<double>());
  EXPECT_GT(h["trained"]["save_rate"].get<double>(), h["still_keeper"]["save_rate"].get<double>());
}

TEST_F(StageReportTest, ReportMdStandsBesideTheThesis) {
  const std::string md = ReadAll(File("report.md"));
  for (const char* text : {"# Goal Defending", "Figure 7.16", "Figure 7.14", "99.1%", "](fitness.png)",
                           "](episode.png)", "heldout.json", "population 6 \u00d7 1 generations", "preset `tiny`",
                           "GA best", "local maximum", "```protobuf", "| final: trained (best.textproto) |",
                           "### Hill climbers", "| climber (start rank) |", "went to climbers that never improved"})
    EXPECT_NE(md.find(text), std::string::npos) << text;
  // Judged under STRICT, the stage is also read under the thesis's rule beside its 99.1%.
  char thesis_rule[160];
  std::snprintf(thesis_rule, sizeof thesis_rule,
                "under the thesis's rule (a save at the first touch) the trained keeper saves %.1f%%.",
                ThesisRulePercent(ReadAll(File("heldout.json"))));
  EXPECT_NE(md.find(thesis_rule), std::string::npos) << thesis_rule;
  EXPECT_NE(md.find(DotOnPath() ? "](network.svg)" : "network.dot"), std::string::npos);
  // Defending's GA is seeded with its template: the training table gives its fitness.
  EXPECT_NE(md.find("the template as written (first individual)"), std::string::npos);
  // The network as text: best.textproto whole.
  EXPECT_NE(md.find(ReadAll(File("best.textproto"))), std::string::npos);
}

TEST_F(StageReportTest, PipelineReportHasAResultsRowForTheStage) {
  const Result run = Coordinator({"report", "--pipeline-dir", dir_->path().string()}, dir_->path());
  ASSERT_TRUE(Succeeded(run));
  const std::string md = ReadAll(dir_->path() / "report.md");
  EXPECT_NE(md.find("| stage | ours (held-out) | thesis | target | met? |"), std::string::npos) << md;
  const std::vector<std::string> row = Cells(LineStartingWith(md, "| [Goal Defending](defending/report.md) (`defending`) |"));
  ASSERT_EQ(row.size(), 5u) << md;
  const std::string ours = row[1].substr(0, row[1].find("% saves of 1000 under rule strict, "));
  EXPECT_TRUE(ours.size() < row[1].size() && DecimalBetween(ours, "", "")) << row[1];
  // The stage trains under STRICT; beside the thesis's 99.1% it is also read under the
  // thesis's rule, where every touched shot is a save.
  char expected[96];
  std::snprintf(expected, sizeof expected, "under rule strict, %.1f%% under the thesis's (a save at the first touch)",
                ThesisRulePercent(ReadAll(File("heldout.json"))));
  EXPECT_NE(row[1].find(expected), std::string::npos) << row[1] << " / " << expected;
  EXPECT_EQ(row[2].rfind("99.1%", 0), 0u) << row[2];
  EXPECT_EQ(row[3], "\u2265 99% saves under the thesis's rule");
  EXPECT_TRUE(IsSaveRateVerdict(row[4])) << row[4];
  EXPECT_NE(md.find("Total training wall time"), std::string::npos);
  EXPECT_NE(md.find("](defending/fitness.png)"), std::string::npos);
  EXPECT_NE(md.find("](defending/episode.png)"), std::string::npos);
  EXPECT_EQ(md.find("pursuit/"), std::string::npos);   // only the stages present
}

// The folder's own summary.json names the config and preset; once the config changes, the
// report refuses to guess that it still describes the run.
TEST_F(StageReportTest, ConfigAndPresetComeFromSummaryJsonUnlessTheConfigChanged) {
  EXPECT_NE(ReadAll(File("report.md")).find("(from summary.json)"), std::string::npos);
  const fs::path root = dir_->path();
  const fs::path copy = root / "changed" / "defending";
  fs::create_directories(copy);
  for (const char* name : {"summary.json", "best.textproto", "generations.csv"}) fs::copy_file(File(name), copy / name);
  const fs::path config = root / "changed" / "defending.textproto";
  WriteAll(config, ReadAll(kDefendingConfig) + "\n# edited\n");
  nlohmann::json summary = nlohmann::json::parse(ReadAll(copy / "summary.json"));
  summary["config_path"] = config.string();
  WriteAll(copy / "summary.json", summary.dump(2));
  EXPECT_TRUE(IsInputError(Coordinator({"report", "--stage-dir", copy.string()}, root), "changed since"));
}

TEST_F(StageReportTest, ExplicitConfigAndPresetAgreeAndAWrongPresetIsRefused) {
  const Result ok = Coordinator({"report", "--stage-dir", stage_, "--stage", "defending", "--config", kDefendingConfig,
                                 "--preset", "tiny"},
                                dir_->path());
  EXPECT_TRUE(Succeeded(ok));
  EXPECT_NE(ReadAll(File("report.md")).find("(from --config, --preset)"), std::string::npos);
  // The quick preset trains 10 generations: generations.csv has too few rows for it.
  const Result wrong = Coordinator({"report", "--stage-dir", stage_, "--config", kDefendingConfig, "--preset", "quick"},
                                   dir_->path());
  EXPECT_TRUE(IsInputError(wrong, "generations.csv"));
}

TEST_F(StageReportTest, BadInputIsAnInputErrorNamingTheFile) {
  const fs::path root = dir_->path();
  EXPECT_TRUE(IsInputError(Coordinator({"report", "--stage-dir", (root / "nowhere").string()}, root), "nowhere"));
  EXPECT_TRUE(IsInputError(Coordinator({"report", "--pipeline-dir", (root / "nowhere").string()}, root), "nowhere"));
  EXPECT_TRUE(IsInputError(Coordinator({"report"}, root), "--stage-dir"));

  // A copy of the stage without generations.csv.
  const fs::path copy = root / "copy" / "defending";
  fs::create_directories(copy);
  for (const char* name : {"summary.json", "best.textproto"}) fs::copy_file(File(name), copy / name);
  EXPECT_TRUE(IsInputError(Coordinator({"report", "--stage-dir", copy.string()}, root), "generations.csv"));
  fs::copy_file(File("generations.csv"), copy / "generations.csv");
  // A summary.json from before config_path (schema 0) needs --config, and says so.
  nlohmann::json summary = nlohmann::json::parse(ReadAll(copy / "summary.json"));
  for (const char* key : {"schema_version", "config_path", "config_content_hash"}) summary.erase(key);
  WriteAll(copy / "summary.json", summary.dump(2));
  const Result old = Coordinator({"report", "--stage-dir", copy.string()}, root);
  EXPECT_TRUE(IsInputError(old, "summary.json")) << old.err;
  EXPECT_NE(old.err.find("--config"), std::string::npos) << old.err;
  // The held-out seed must not be the training seed (the config's evaluation_seed: 2).
  EXPECT_TRUE(IsInputError(Coordinator({"report", "--stage-dir", copy.string(), "--config", kDefendingConfig,
                                        "--preset", "tiny", "--heldout-seed", "2"},
                                       root),
                           "--heldout-seed"));
  // A malformed generations.csv is named with its line.
  WriteAll(copy / "generations.csv", "generation,max,mean,min,evaluations,seconds\n0,1,x,1,6,0.1\n");
  EXPECT_TRUE(IsInputError(
      Coordinator({"report", "--stage-dir", copy.string(), "--config", kDefendingConfig, "--preset", "tiny"}, root),
      "generations.csv:2"));
  // A pipeline folder with no stage in it.
  fs::create_directories(root / "empty");
  EXPECT_TRUE(IsInputError(Coordinator({"report", "--pipeline-dir", (root / "empty").string()}, root), "empty"));
}

// --- Units ---------------------------------------------------------------------------------

TEST(NetworkDotTest, NestedNetworksAreClustersAndUnreachedNodesGrey) {
  // The thesis's keeper (Appendix D): three nested networks, node 6 never reached (Figure 7.18).
  const auto network = cgnp::LoadNetwork(Source("configs/thesis/appendix_d_goal_keeper.xml"));
  const std::string dot = cgnp::report::NetworkToDot(*network, "Appendix D");
  EXPECT_EQ(dot.rfind("digraph", 0), 0u);
  EXPECT_EQ(Count(dot, "subgraph cluster_"), 3);
  EXPECT_EQ(Count(dot, "class=\"connection\""), Connections(*network));
  const std::string unreached = DotNodeAttributes(dot, "n6"), reached = DotNodeAttributes(dot, "n1");
  ASSERT_FALSE(unreached.empty()) << dot;
  EXPECT_NE(unreached.find("dashed"), std::string::npos) << unreached;
  EXPECT_NE(unreached.find("#9a9a9a"), std::string::npos) << unreached;
  ASSERT_FALSE(reached.empty()) << dot;
  EXPECT_EQ(reached.find("dashed"), std::string::npos) << reached;
  EXPECT_NE(dot.find("FuzzyLogic"), std::string::npos);
  EXPECT_NE(dot.find("label=\"start\""), std::string::npos);
}

TEST(TrainingTimeTest, QuickAndThesisPresetsHaveTargetsAndAMissSaysByHowMuch) {
  EXPECT_EQ(cgnp::report::TrainingTimeTarget("quick"), 600);
  EXPECT_EQ(cgnp::report::TrainingTimeTarget("thesis"), 5400);
  EXPECT_EQ(cgnp::report::TrainingTimeTarget("tiny"), 0);
  EXPECT_EQ(cgnp::report::TrainingTimeVerdict(301, 600), "yes (4 min 59 s to spare)");
  EXPECT_EQ(cgnp::report::TrainingTimeVerdict(7200, 3600), "no: 1 h 00 min over (2.00 x)");
}

TEST(FitnessPlotTest, ReadsGenerationsAndNamesTheLineOfAnError) {
  TempDir dir;
  const std::string path = (dir.path() / "generations.csv").string();
  WriteAll(path, "generation,max,mean,min,evaluations,seconds\n0,2,1,0.5,6,0.1\n1,2.5,1.5,1,12,0.1\n");
  const auto rows = cgnp::ReadGenerations(path);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].generation, 1);
  EXPECT_EQ(rows[1].max, 2.5);
  EXPECT_EQ(rows[1].mean, 1.5);
  EXPECT_EQ(rows[1].evaluations, 12u);
  const std::string svg = cgnp::report::DrawFitnessSvg(rows, {"t", 0, {}});
  EXPECT_NE(svg.find("class=\"max\""), std::string::npos);
  EXPECT_NE(svg.find("hill climbing"), std::string::npos);
  EXPECT_EQ(PngSize(cgnp::report::DrawFitnessPng(rows, {"t", -1, {}})).first, cgnp::report::kFitnessPlotWidth);

  WriteAll(path, "generation,max,mean,min,evaluations,seconds\n0,2,1,0.5,6,0.1\n1,2.5,1.5,6,0.1\n");
  try {
    cgnp::ReadGenerations(path);
    FAIL() << "no error";
  } catch (const cgnp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3"), std::string::npos) << e.what();
  }
  WriteAll(path, "generation,max,mean,min,evaluations,seconds\n");
  EXPECT_THROW(cgnp::ReadGenerations(path), cgnp::InputError);
  EXPECT_THROW(cgnp::ReadGenerations((dir.path() / "none.csv").string()), cgnp::InputError);
}

}  // namespace
