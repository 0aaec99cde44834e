// Behaviour pinned down: the smoke config and every stage config at the tiny preset are
// trained by the real coordinator (in-process, so the test needs no DDS domain) and reported
// by `cgnp-coordinator report`, and what they write is compared with the outputs recorded in
// tests/data/golden/ from an earlier commit. A refactoring must leave these unchanged; a
// change of results must re-record them in the commit that makes it, and say why:
//
//   CGNP_RECORD_GOLDEN=1 build/bin/cgnp_golden_tests
//
// CGNP_GOLDEN_COORDINATOR=PATH runs another build's cgnp-coordinator instead of this one's:
// recording with the parent commit's binary pins what a refactoring must keep.
//
// Compared: best.textproto, gen0_best.textproto and ga_best.textproto byte for byte (the
// latter two where recorded); generations.csv without its `seconds` column;
// summary.json and heldout.json as JSON, every recorded key with its recorded value, except
// the fields that measure time or the machine (wall_seconds, workers_seen, dispatch,
// config_path). Keys the recording does not have are allowed, so that outputs may grow.
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command_runner.h"
#include "normalised_outputs.h"

namespace {

namespace fs = std::filesystem;

using cgnp::testing::GenerationsWithoutSeconds;
using cgnp::testing::ReadAll;
using cgnp::testing::Result;
using cgnp::testing::Source;
using cgnp::testing::SummaryWithoutTimings;
using cgnp::testing::TempDir;
using cgnp::testing::WriteAll;

const fs::path kGoldenDir = Source("tests/data/golden");

bool Recording() {
  const char* record = std::getenv("CGNP_RECORD_GOLDEN");
  return record && std::string(record) == "1";
}

Result Coordinator(const std::vector<std::string>& args, const fs::path& dir) {
  const char* other = std::getenv("CGNP_GOLDEN_COORDINATOR");
  return cgnp::testing::RunCommand(other && *other ? other : CGNP_COORDINATOR_BIN, args, dir);
}

::testing::AssertionResult Ran(const Result& run) {
  if (run.status != 0) return ::testing::AssertionFailure() << "exit status " << run.status << ", stderr: " << run.err;
  return ::testing::AssertionSuccess();
}

nlohmann::json WithoutTimings(nlohmann::json summary) {
  summary = SummaryWithoutTimings(std::move(summary));
  summary.erase("config_path");   // where the checkout is, not what the run did
  return summary;
}

// Every key of `recorded` is in `actual` with the same value; `where` names the file.
void ExpectJsonCovers(const nlohmann::json& recorded, const nlohmann::json& actual, const std::string& where) {
  for (const auto& [key, value] : recorded.items()) {
    if (!actual.contains(key)) {
      ADD_FAILURE() << where << ": no \"" << key << "\" (recorded: " << value.dump() << ")";
    } else if (value.is_object() && actual.at(key).is_object()) {
      ExpectJsonCovers(value, actual.at(key), where + "." + key);
    } else {
      EXPECT_EQ(value, actual.at(key)) << where << ": \"" << key << "\" changed";
    }
  }
}

// The outputs of one run folder, normalised, by file name.
struct Outputs {
  std::string best;
  std::string gen0_best, ga_best;   // "" when the run folder has none
  std::string generations;
  nlohmann::json summary;
  nlohmann::json heldout;   // null when the run has no held-out evaluation
};

Outputs ReadOutputs(const fs::path& dir) {
  Outputs o;
  o.best = ReadAll(dir / "best.textproto");
  if (fs::exists(dir / "gen0_best.textproto")) o.gen0_best = ReadAll(dir / "gen0_best.textproto");
  if (fs::exists(dir / "ga_best.textproto")) o.ga_best = ReadAll(dir / "ga_best.textproto");
  o.generations = GenerationsWithoutSeconds(ReadAll(dir / "generations.csv"));
  o.summary = WithoutTimings(nlohmann::json::parse(ReadAll(dir / "summary.json")));
  if (fs::exists(dir / "heldout.json")) o.heldout = nlohmann::json::parse(ReadAll(dir / "heldout.json"));
  return o;
}

void Record(const Outputs& o, const fs::path& golden) {
  fs::create_directories(golden);
  WriteAll(golden / "best.textproto", o.best);
  if (!o.gen0_best.empty()) WriteAll(golden / "gen0_best.textproto", o.gen0_best);
  if (!o.ga_best.empty()) WriteAll(golden / "ga_best.textproto", o.ga_best);
  WriteAll(golden / "generations.csv", o.generations);
  WriteAll(golden / "summary.json", o.summary.dump(2) + "\n");
  if (!o.heldout.is_null()) WriteAll(golden / "heldout.json", o.heldout.dump(2) + "\n");
}

// Compares the run folder `dir` with tests/data/golden/<name>, or records it there.
void CheckAgainstGolden(const fs::path& dir, const std::string& name) {
  SCOPED_TRACE(name);
  const Outputs actual = ReadOutputs(dir);
  const fs::path golden = kGoldenDir / name;
  if (Recording()) return Record(actual, golden);
  ASSERT_TRUE(fs::exists(golden / "best.textproto")) << golden << ": nothing recorded (CGNP_RECORD_GOLDEN=1 records)";
  EXPECT_EQ(ReadAll(golden / "best.textproto"), actual.best) << name << "/best.textproto changed";
  for (const auto& [file, text] : {std::pair{"gen0_best.textproto", &actual.gen0_best}, std::pair{"ga_best.textproto", &actual.ga_best}})
    if (fs::exists(golden / file)) {
      EXPECT_EQ(ReadAll(golden / file), *text) << name << "/" << file << " changed";
    }
  EXPECT_EQ(ReadAll(golden / "generations.csv"), actual.generations) << name << "/generations.csv changed";
  ExpectJsonCovers(nlohmann::json::parse(ReadAll(golden / "summary.json")), actual.summary, name + "/summary.json");
  if (fs::exists(golden / "heldout.json")) {
    ASSERT_FALSE(actual.heldout.is_null()) << name << ": no heldout.json";
    ExpectJsonCovers(nlohmann::json::parse(ReadAll(golden / "heldout.json")), actual.heldout, name + "/heldout.json");
  }
}

void Train(const std::string& config, const std::vector<std::string>& extra, const fs::path& out, const fs::path& tmp) {
  std::vector<std::string> args = {"train", "--config", config, "--out", out.string(), "--in-process", "--threads", "2"};
  args.insert(args.end(), extra.begin(), extra.end());
  ASSERT_TRUE(Ran(Coordinator(args, tmp))) << config;
}

TEST(GoldenOutputsTest, SmokeRunMatchesTheRecordedOutputs) {
  TempDir tmp;
  Train(Source("configs/smoke.textproto"), {}, tmp.path() / "smoke", tmp.path());
  CheckAgainstGolden(tmp.path() / "smoke", "smoke");
}

// The stages in pipeline order: the keeper stages nest the earlier stages' best networks,
// found through CGNP_STAGES as scripts/train.sh sets it.
TEST(GoldenOutputsTest, EveryStageAtTheTinyPresetMatchesTheRecordedOutputs) {
  TempDir tmp;
  ASSERT_EQ(::setenv("CGNP_STAGES", tmp.path().c_str(), 1), 0);
  for (const std::string stage : {"pursuit", "rotation", "defending", "keeper", "keeper_thesis_conditions"}) {
    const std::string config = Source("configs/stages/" + stage + ".textproto");
    const fs::path dir = tmp.path() / stage;
    Train(config, {"--preset", "tiny"}, dir, tmp.path());
    ASSERT_TRUE(Ran(Coordinator({"report", "--stage-dir", dir.string(), "--stage", stage, "--config", config,
                                 "--preset", "tiny"},
                                tmp.path())))
        << stage;
    CheckAgainstGolden(dir, stage);
  }
}

}  // namespace
