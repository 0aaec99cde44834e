// What the container image runs, as far as it can be run without a container engine (the
// image itself is tested by the opt-in scripts/container_test.sh): the Dockerfile builds and
// `cmake --install`s the project; here the same install goes into a temporary prefix, and
// its entry point, run with nothing but the environment an image gets, starts a worker that
// takes the installed DDS config and serves a run, answers --help and passes bare flags on
// to the worker.
#include <gtest/gtest.h>

#include <filesystem>

#include "harness.h"

namespace cgnp::testing {
namespace {

using std::chrono::seconds;

TEST(ContainerTest, TheInstalledEntryPointStartsAWorkerThatJoinsARun) {
  TempDir dir;
  const std::string build = std::filesystem::path(CoordinatorBinary()).parent_path().parent_path().string();
  const std::string prefix = dir / "prefix";
  Process install({"/usr/bin/env", "cmake", "--install", build, "--prefix", prefix}, dir / "install.log");
  ASSERT_EQ(install.Wait(seconds(60)), 0) << ReadText(dir / "install.log");
  for (const char* installed : {"bin/cgnp-worker", "bin/cgnp-coordinator", "bin/cgnp-entrypoint",
                                "share/cgnp/dds/loopback.xml", "share/cgnp/dds/lan.xml", "share/cgnp/stages/keeper.textproto"})
    ASSERT_TRUE(std::filesystem::exists(prefix + "/" + installed)) << installed;

  // As in the image: configured by environment only (no CGNP_CONFIG_DIR, no CYCLONEDDS_URI),
  // DDS over the installed lan.xml on the given address (127.0.0.1 here, so loopback).
  const int domain = TestDomain();
  Process worker({"/usr/bin/env", "-i", "PATH=/usr/bin:/bin", "CGNP_DDS_ADDRESS=127.0.0.1", "CGNP_THREADS=1",
                  "CGNP_DOMAIN=" + std::to_string(domain), prefix + "/bin/cgnp-entrypoint", "worker", "--worker-id",
                  "boxed"},
                 dir / "worker.log");
  const std::string log = dir / "coordinator.log";
  Process coordinator(TrainCommand(SourcePath("configs/smoke.textproto"), dir / "out", domain), log);
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(log) << ReadText(dir / "worker.log");
  EXPECT_TRUE(FileContains(log, "worker boxed joined (1 threads"));
  EXPECT_EQ(Summary(dir / "out")["workers_seen"], 1);
  EXPECT_TRUE(FileContains(dir / "worker.log", prefix + "/bin/../share/cgnp/dds/lan.xml"));
}

TEST(ContainerTest, TheEntryPointAnswersHelpAndGivesBareFlagsToTheWorker) {
  TempDir dir;
  const std::string entrypoint = SourcePath("scripts/container_entrypoint.sh");
  // The worker beside the entry point, as in the image (it runs the programs next to it).
  std::filesystem::create_symlink(WorkerBinary(), dir / "cgnp-worker");
  std::filesystem::copy_file(entrypoint, dir / "cgnp-entrypoint");
  const std::string env = "PATH=/usr/bin:/bin";

  Process help({"/usr/bin/env", "-i", env, dir / "cgnp-entrypoint", "--help"}, dir / "help.log");
  EXPECT_EQ(help.Wait(seconds(30)), 0) << ReadText(dir / "help.log");
  EXPECT_TRUE(FileContains(dir / "help.log", "Usage: cgnp-entrypoint")) << ReadText(dir / "help.log");
  EXPECT_TRUE(FileContains(dir / "help.log", "--threads")) << ReadText(dir / "help.log");

  // A bare flag is the worker's: --threads 0 is out of its range, one line and status 2.
  Process bad({"/usr/bin/env", "-i", env, dir / "cgnp-entrypoint", "--threads", "0"}, dir / "bad.log");
  EXPECT_EQ(bad.Wait(seconds(30)), 2) << ReadText(dir / "bad.log");
  EXPECT_TRUE(FileContains(dir / "bad.log", "--threads")) << ReadText(dir / "bad.log");

  // The healthcheck outside a container: PID 1 is not one of the programs.
  Process health({"/usr/bin/env", "-i", env, dir / "cgnp-entrypoint", "health"}, dir / "health.log");
  EXPECT_EQ(health.Wait(seconds(30)), 1) << ReadText(dir / "health.log");
  EXPECT_TRUE(FileContains(dir / "health.log", "health: PID 1 is")) << ReadText(dir / "health.log");
}

}  // namespace
}  // namespace cgnp::testing
