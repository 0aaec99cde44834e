// The run folder's files (coordinator/run_outputs/) and the trainer's RunState: each record
// read back is the record written, files of the coordinator before them (commit 7c27c4f,
// tests/data/checkpoint_7c27c4f) still read, and that commit's checkpoint resumes to the
// outputs its uninterrupted run wrote.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cgnp/genome.h"
#include "cgnp/network_io.h"
#include "command_runner.h"
#include "in_process_evaluator.h"
#include "run_outputs/checkpoint_file.h"
#include "run_outputs/generations_csv.h"
#include "run_outputs/run_identity.h"
#include "run_outputs/summary.h"
#include "run_state.h"
#include "trainer.h"
#include "training_config.h"
#include "util/input_error.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

namespace fs = std::filesystem;
using testing::Source;
using testing::TempDir;

const std::string kOld = Source("tests/data/checkpoint_7c27c4f");

TrainingPlan OldPlan() { return LoadTrainingPlan(kOld + "/config.textproto", "", std::nullopt); }

std::vector<GeneInfo> GenesOf(const TrainingPlan& plan) {
  return ListGenes(*BuildNetwork(plan.definition.network(), BuildContext{"run definition", "", "", 0}));
}

TEST(GenerationsCsvTest, ARowReadBackIsTheRowWrittenBitForBit) {
  const double tricky[] = {0.1, -2.5e-310 /* subnormal */, 1e300, 0.27456157117755048, -0.0};
  for (double v : tricky) {
    const GenerationRow row{.generation = 7, .max = v, .mean = v / 3, .min = -v, .evaluations = 1u << 20, .seconds = v};
    const GenerationRow back = ParseGenerationRow(FormatGenerationRow(row), "here");
    EXPECT_EQ(std::memcmp(&back.max, &row.max, sizeof(double)), 0) << v;
    EXPECT_EQ(FormatGenerationRow(back), FormatGenerationRow(row));
  }
  // What the trainer computed goes in a checkpoint as it is, infinities included.
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ParseGenerationRow(FormatGenerationRow({.max = inf, .min = -inf}), "here").min, -inf);
  EXPECT_THROW(ParseGenerationRow("1,2,3,4,5", "here"), InputError);
  EXPECT_THROW(ParseGenerationRow("1,2,3,4,-5,6", "here"), InputError);
}

TEST(GenerationsCsvTest, TheOldFileReadsAndWritesBackTheSameBytes) {
  TempDir dir;
  const std::string old_path = kOld + "/uninterrupted/generations.csv";
  const std::vector<GenerationRow> rows = ReadGenerations(old_path);
  ASSERT_EQ(rows.size(), 7u);   // generations 0..4, then 2 hill-climbing rounds
  EXPECT_EQ(rows.back().generation, 6);
  EXPECT_EQ(rows.back().evaluations, 378u);
  const std::string path = (dir.path() / kGenerationsFile).string();
  WriteGenerations(path, rows);
  EXPECT_EQ(ReadFile(path), ReadFile(old_path));
}

TEST(SummaryTest, ADoneAndAFailedSummaryReadBackAsWritten) {
  TempDir dir;
  const std::string path = (dir.path() / kSummaryFile).string();
  RunSummary done;
  done.name = "n";
  done.preset = "tiny";
  done.config_path = "/c.textproto";
  done.config_content_hash = "0123456789abcdef";
  done.status = kStatusDone;
  done.best_fitness = 0.1;
  done.ga_best_fitness = -3;
  done.hc_best_fitness = 1.0 / 3;
  done.hc_local_max_reached = true;
  done.best_metrics = {{"saves", 3}, {"rate", 0.7}};
  done.template_fitness = 0.25;
  done.hc_rounds = 2;
  done.evaluations = 1234567890123ull;
  done.ga_evaluations = 1234567890000ull;
  done.hc_evaluations = 123;
  done.climber_evaluations = {100, 20, 3};
  done.climbers = SummariseClimbers({0.5, 0.4, 0.3}, {0.5, 0.7, 1.0 / 3}, {100, 20, 3}, {0, 2, 1});
  done.wall_seconds = 1.5;
  done.workers_seen = 4;
  done.dispatch = {{"replays", 1}};
  WriteSummary(path, done);
  const nlohmann::json written = nlohmann::json::parse(ReadFile(path));
  EXPECT_FALSE(written.contains("message"));   // the keys of a finished run only
  EXPECT_NE(ReadFile(path).find("\"status\": \"done\""), std::string::npos);   // what train.sh greps
  const RunSummary back = ReadSummary(path);
  EXPECT_EQ(back.schema_version, kSummarySchemaVersion);
  EXPECT_EQ(back.preset, done.preset);
  EXPECT_EQ(back.config_path, done.config_path);
  EXPECT_EQ(back.config_content_hash, done.config_content_hash);
  EXPECT_EQ(back.hc_best_fitness, done.hc_best_fitness);
  EXPECT_EQ(back.best_metrics, done.best_metrics);
  EXPECT_EQ(back.template_fitness, done.template_fitness);
  EXPECT_EQ(back.evaluations, done.evaluations);
  EXPECT_EQ(back.ga_evaluations, done.ga_evaluations);
  EXPECT_EQ(back.hc_evaluations, done.hc_evaluations);
  EXPECT_EQ(back.climber_evaluations, done.climber_evaluations);
  ASSERT_EQ(back.climbers.size(), 3u);
  EXPECT_EQ(back.climbers[2].end_fitness, 1.0 / 3);
  EXPECT_EQ(ClimbersToJson(back.climbers), ClimbersToJson(done.climbers));
  EXPECT_EQ(back.dispatch, done.dispatch);
  EXPECT_TRUE(back.done());

  RunSummary failed;
  failed.status = "interrupted";
  failed.message = "why";
  failed.generation = 3;
  WriteSummary(path, failed);
  EXPECT_FALSE(nlohmann::json::parse(ReadFile(path)).contains("best_fitness"));
  const RunSummary failed_back = ReadSummary(path);
  EXPECT_EQ(failed_back.message, "why");
  EXPECT_EQ(failed_back.generation, 3);
  EXPECT_FALSE(failed_back.done());
}

// Ranks, improvement and the evaluations on climbers that never improved (issue 15).
TEST(ClimberSummaryTest, AccountsRankClimbersAndCountWhatTheNonImproversCost) {
  const std::vector<ClimberSummary> c =
      SummariseClimbers({0.9, 0.8, 0.7, 0.6}, {0.9, 0.95, 0.7, 0.9}, {40, 30, 20, 10}, {0, 3, 0, 1});
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].start_rank, 1);
  EXPECT_EQ(c[3].start_rank, 4);
  EXPECT_EQ(c[1].end_rank, 1);
  EXPECT_EQ(c[0].end_rank, 2) << "tied with climber 4 at 0.9, chosen earlier";
  EXPECT_EQ(c[3].end_rank, 3);
  EXPECT_EQ(c[2].end_rank, 4);
  EXPECT_FALSE(c[0].improved());
  EXPECT_TRUE(c[1].improved());
  EXPECT_EQ(EvaluationsOnClimbersThatNeverImproved(c), 40u + 20u);
  EXPECT_TRUE(SummariseClimbers({0.9}, {0.9}, {1}, {}).empty()) << "moves not kept: no accounts";
  EXPECT_THROW(ClimbersFromJson(nlohmann::json::array({{{"start_rank", "x"}}}), "here"), InputError);
  EXPECT_THROW(ClimbersFromJson(nlohmann::json::object(), "here"), InputError);
}

TEST(SummaryTest, AnOldSummaryReadsWithoutTheNewFieldsAndANewerOneIsRefused) {
  const RunSummary old = ReadSummary(kOld + "/uninterrupted/summary.json");
  EXPECT_EQ(old.schema_version, 0);
  EXPECT_EQ(old.config_path, "");
  EXPECT_EQ(old.config_content_hash, "");
  EXPECT_EQ(old.preset, std::optional<std::string>(""));
  EXPECT_TRUE(old.done());
  EXPECT_EQ(old.best_fitness, 2.0600752273420269);
  EXPECT_EQ(old.evaluations, 378u);
  EXPECT_EQ(old.best_metrics.at("saves"), 30);
  // A failure summary of old had no preset.
  EXPECT_FALSE(ParseSummary(R"({"status": "failed", "message": "m", "generation": 2})", "s").preset);
  EXPECT_THROW(ParseSummary(R"({"schema_version": 99, "status": "done"})", "s"), InputError);
  EXPECT_THROW(ParseSummary(R"({"status": 3})", "s"), InputError);
  EXPECT_THROW(ParseSummary("[1]", "s"), InputError);
}

TEST(RunIdentityTest, ReadsBackAsWritten) {
  TempDir dir;
  const std::string path = (dir.path() / kRunIdentityFile).string();
  const RunIdentity written{.run_id = "keeper-0123abcd", .name = "keeper", .config_path = "/c/keeper.textproto",
                            .preset = "tiny", .config_content_hash = "00ff00ff00ff00ff"};
  WriteRunIdentity(path, written);
  EXPECT_EQ(ReadRunIdentity(path).schema_version, kRunIdentitySchemaVersion);
  EXPECT_EQ(ReadRunIdentity(path), written) << ReadFile(path);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1) << "no temporary left";
  // An --in-process run has no run id, and a config without a preset none.
  WriteRunIdentity(path, RunIdentity{.config_path = "/c/smoke.textproto"});
  EXPECT_EQ(ReadRunIdentity(path).run_id, "");
  EXPECT_EQ(ReadRunIdentity(path).preset, "");
}

// The error of ParseRunIdentity(text, "here/run.json"), "" when it reads.
std::string RunIdentityError(const std::string& text) {
  try {
    ParseRunIdentity(text, "here/run.json");
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

TEST(RunIdentityTest, RefusesWhatIsNotOneNamingTheFileAndWhy) {
  const std::string good = R"("run_id": "r", "name": "n", "config_path": "/c", "preset": "", "config_content_hash": "h")";
  EXPECT_EQ(RunIdentityError(R"({"schema_version": 1, )" + good + "}"), "");
  EXPECT_NE(RunIdentityError("not json").find("here/run.json: not a JSON object"), std::string::npos);
  EXPECT_NE(RunIdentityError("[1]").find("here/run.json: not a JSON object"), std::string::npos);
  EXPECT_NE(RunIdentityError(R"({"schema_version": 2, )" + good + "}").find("schema_version 2 is newer"),
            std::string::npos);
  EXPECT_NE(RunIdentityError("{" + good + "}").find("schema_version"), std::string::npos) << "a key missing";
  EXPECT_NE(RunIdentityError(R"({"schema_version": 1, "run_id": 7, "name": "n", "config_path": "/c", "preset": "",
                                 "config_content_hash": "h"})").find("here/run.json"),
            std::string::npos) << "a key of the wrong type";
  EXPECT_NE(RunIdentityError(R"({"schema_version": 1, "run_id": "r", "name": "n", "config_path": "", "preset": "",
                                 "config_content_hash": "h"})").find("\"config_path\" is empty"),
            std::string::npos);
  TempDir dir;
  EXPECT_THROW(ReadRunIdentity((dir.path() / kRunIdentityFile).string()), InputError) << "a missing file";
}

// Decoding the old checkpoint and encoding it again gives it back, field for field (not byte
// for byte: protobuf writes map fields, the metrics, in no fixed order). A field RunState
// drops in either direction shows here.
TEST(RunStateTest, TheOldCheckpointDecodesAndEncodesToItsOwnBytes) {
  const TrainingPlan plan = OldPlan();
  const std::string path = kOld + "/" + kCheckpointFile;
  // Under its own hash: the platform calibration changed the resolved scenario, and with it
  // today's hash of this config (see the next tests); decoding does not depend on it.
  pb::Checkpoint stored;
  ASSERT_TRUE(stored.ParseFromString(ReadFile(path)));
  const pb::Checkpoint old = ReadCheckpoint(path, stored.config_hash());
  const RunState state = RunState::FromCheckpoint(old, plan, GenesOf(plan), path);
  EXPECT_EQ(state.search.generation, 1);
  EXPECT_EQ(state.search.rows.size(), 2u);
  const pb::Checkpoint again = state.ToCheckpoint(stored.config_hash(), old.training_seconds());
  std::string differences;
  google::protobuf::util::MessageDifferencer differencer;
  differencer.ReportDifferencesToString(&differences);
  EXPECT_TRUE(differencer.Compare(old, again)) << differences;
}

TEST(RunStateTest, ACheckpointOfAnotherConfigIsRefusedNamingBothHashes) {
  try {
    ReadCheckpoint(kOld + "/" + kCheckpointFile, "0000000000000000");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0000000000000000"), std::string::npos) << e.what();
  }
}

// The checkpoint 7c27c4f wrote in generation 2 was trained on the platform before its
// calibration (set wheel speeds, 1 m/s, a keeper_line_mm field): today's plan of the same
// config resolves another scenario, so --resume refuses it, naming the file and why, rather
// than continuing a run whose results would no longer be the same. (Resumed by the trainer of
// the run_outputs change before the calibration, it ended on 7c27c4f's uninterrupted outputs,
// uninterrupted/.)
TEST(RunStateTest, ACheckpointFromBeforeThePlatformCalibrationIsRefusedOnResume) {
  TempDir dir;
  const std::string out = (dir.path() / "resumed").string();
  fs::create_directories(out);
  fs::copy_file(kOld + "/" + kCheckpointFile, out + "/" + kCheckpointFile);
  const TrainingPlan plan = OldPlan();
  InProcessEvaluator evaluator(plan.definition, 2, 3, nullptr);
  try {
    Trainer(plan, evaluator, out, nullptr).Run(/*resume=*/true);
    FAIL() << "resumed a checkpoint of another platform";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(out + "/" + kCheckpointFile), std::string::npos) << message;
    EXPECT_NE(message.find("belongs to another config"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace cgnp
