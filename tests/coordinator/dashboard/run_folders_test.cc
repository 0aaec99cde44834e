// RunFolders: the runs below --runs, read through run_outputs/ from files written by it.
#include "dashboard/run_folders.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "command_runner.h"
#include "run_outputs/checkpoint_file.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

const std::vector<GenerationRow> kRows = {{0, 0.5, 0.2, 0.0, 16, 1}, {1, 0.75, 0.3, 0.1, 30, 1}};

void WriteFinished(const fs::path& dir) {
  fs::create_directories(dir);
  RunSummary s;
  s.name = "keeper";
  s.status = "done";
  s.best_fitness = 0.75;
  WriteSummary((dir / kSummaryFile).string(), s);
  WriteGenerations((dir / kGenerationsFile).string(), kRows);
}

void WriteUnderWay(const fs::path& dir, int rows) {
  fs::create_directories(dir);
  pb::Checkpoint c;
  c.set_phase("ga");
  c.set_generation(rows - 1);
  c.set_training_seconds(2.5);
  for (int i = 0; i < rows; ++i) c.add_csv_rows(FormatGenerationRow(kRows[i]));
  WriteCheckpoint((dir / kCheckpointFile).string(), c);
}

TEST(RunFoldersTest, FindsEveryRunFolderBelowTheRootByName) {
  TempDir root;
  WriteFinished(root.path() / "tiny" / "keeper");
  WriteUnderWay(root.path() / "tiny" / "defending" / "seed_3", 1);
  fs::create_directories(root.path() / "tiny" / "empty");
  WriteFinished(root.path() / "a" / "b" / "c" / "deep");          // kRunFolderDepth folders down
  WriteFinished(root.path() / "a" / "b" / "c" / "d" / "too_deep");
  RunFolders folders(root.path());
  std::vector<FolderRun> runs = folders.Scan();
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].name, "a/b/c/deep");
  runs.erase(runs.begin());
  EXPECT_EQ(runs[0].name, "tiny/defending/seed_3");
  EXPECT_EQ(runs[1].name, "tiny/keeper");
  ASSERT_TRUE(runs[1].summary);
  EXPECT_EQ(runs[1].summary->best_fitness, 0.75);
  EXPECT_EQ(runs[1].rows, kRows);
  EXPECT_FALSE(runs[0].summary);
  EXPECT_EQ(runs[0].checkpoint_phase, "ga");
  EXPECT_EQ(runs[0].checkpoint_seconds, 2.5);
  EXPECT_EQ(runs[0].rows, std::vector<GenerationRow>(kRows.begin(), kRows.begin() + 1));
}

TEST(RunFoldersTest, TheRootItselfIsARunNamedAsItsFolder) {
  TempDir root;
  WriteFinished(root.path() / "smoke");
  const std::vector<FolderRun> runs = RunFolders(root.path() / "smoke/").Scan();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].name, "smoke");
}

TEST(RunFoldersTest, ANewCheckpointIsReadAgain) {
  TempDir root;
  WriteUnderWay(root.path() / "run", 1);
  RunFolders folders(root.path());
  EXPECT_EQ(folders.Scan()[0].rows.size(), 1u);
  WriteUnderWay(root.path() / "run", 2);
  EXPECT_EQ(folders.Scan()[0].rows.size(), 2u);
  WriteFinished(root.path() / "run");
  EXPECT_TRUE(folders.Scan()[0].summary);
}

TEST(RunFoldersTest, ABrokenFileIsShownNotFatal) {
  TempDir root;
  fs::create_directories(root.path() / "broken");
  root.File("broken/summary.json", "{ not json");
  WriteFinished(root.path() / "fine");
  const std::vector<FolderRun> runs = RunFolders(root.path()).Scan();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_NE(runs[0].error.find("summary.json"), std::string::npos) << runs[0].error;
  EXPECT_TRUE(runs[1].error.empty());
}

// A run that just started has run.json only; a resumed run writes it again, with its new
// run id, and the scan reads it again.
TEST(RunFoldersTest, ARunJsonAloneIsARunAndANewOneIsReadAgain) {
  TempDir root;
  fs::create_directories(root.path() / "starting");
  const std::string path = (root.path() / "starting" / kRunIdentityFile).string();
  WriteRunIdentity(path, RunIdentity{.run_id = "keeper-1", .name = "keeper", .config_path = "/c"});
  RunFolders folders(root.path());
  std::vector<FolderRun> runs = folders.Scan();
  ASSERT_EQ(runs.size(), 1u);
  ASSERT_TRUE(runs[0].identity) << runs[0].error;
  EXPECT_EQ(runs[0].identity->run_id, "keeper-1");
  WriteRunIdentity(path, RunIdentity{.run_id = "keeper-22", .name = "keeper", .config_path = "/c"});
  runs = folders.Scan();
  ASSERT_TRUE(runs[0].identity);
  EXPECT_EQ(runs[0].identity->run_id, "keeper-22");
  root.File("starting/run.json", "{}");
  runs = folders.Scan();
  EXPECT_NE(runs[0].error.find("run.json"), std::string::npos) << "a broken run.json is shown, not fatal";
}

TEST(RunFoldersTest, AMissingRootHasNoRuns) {
  TempDir root;
  EXPECT_TRUE(RunFolders(root.path() / "nothing").Scan().empty());
}

}  // namespace
}  // namespace cgnp
