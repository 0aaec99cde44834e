// The container image, as far as it can be checked without a container engine (none runs
// here): the Dockerfile installs the scripts' own package list with the scripts' own code,
// and its entry point, run as the image would run it, starts a worker that joins a run.
#include <gtest/gtest.h>

#include <regex>

#include "harness.h"

namespace cgnp::testing {
namespace {

using std::chrono::seconds;

TEST(ContainerTest, TheImageInstallsThePackageListWithTheSetupScriptsCode) {
  const std::string dockerfile = ReadText(SourcePath("Dockerfile"));
  EXPECT_TRUE(std::regex_search(dockerfile, std::regex("^FROM debian:bookworm\\s*$", std::regex::multiline)));
  EXPECT_NE(dockerfile.find("source /src/scripts/lib/setup.sh && cgnp_ensure_packages && cgnp_build"), std::string::npos);
  // No package named anywhere else: only scripts/packages.txt, through setup.sh.
  EXPECT_EQ(dockerfile.find("apt-get install"), std::string::npos);
  EXPECT_NE(ReadText(SourcePath("scripts/lib/setup.sh")).find("scripts/packages.txt"), std::string::npos);
  EXPECT_NE(dockerfile.find("install -m 755 /src/scripts/container_entrypoint.sh /usr/local/bin/cgnp-entrypoint"),
            std::string::npos);
  EXPECT_NE(dockerfile.find("ENTRYPOINT [\"/usr/local/bin/cgnp-entrypoint\"]"), std::string::npos);
  EXPECT_NE(dockerfile.find("cp -r /src/configs/. /usr/share/cgnp/"), std::string::npos);   // the entry point's configs
  for (const char* ignored : {"build/", "runs/"})
    EXPECT_NE(ReadText(SourcePath(".dockerignore")).find(ignored), std::string::npos) << ignored;
}

TEST(ContainerTest, TheEntryPointStartsAWorkerThatJoinsARun) {
  TempDir dir;
  const int domain = TestDomain();
  const std::string bin = CoordinatorBinary().substr(0, CoordinatorBinary().rfind('/'));
  // As in the image: configuration by environment only, DDS over lan.xml on the given
  // address (here 127.0.0.1, so loopback).
  Process worker({"/usr/bin/env", "-u", "CYCLONEDDS_URI", "PATH=" + bin + ":/usr/bin:/bin", "CGNP_CONFIG_DIR=" + SourcePath("configs"),
                  "CGNP_DDS_ADDRESS=127.0.0.1", "CGNP_THREADS=1", "CGNP_DOMAIN=" + std::to_string(domain), "/bin/sh",
                  SourcePath("scripts/container_entrypoint.sh"), "worker", "--worker-id", "boxed"},
                 dir / "worker.log");
  const std::string log = dir / "coordinator.log";
  Process coordinator(TrainCommand(SourcePath("configs/smoke.textproto"), dir / "out", domain), log);
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(log) << ReadText(dir / "worker.log");
  EXPECT_TRUE(FileContains(log, "worker boxed joined (1 threads"));
  EXPECT_EQ(Summary(dir / "out")["workers_seen"], 1);
  EXPECT_TRUE(FileContains(dir / "worker.log", "lan.xml"));   // it said which DDS config it took
}

}  // namespace
}  // namespace cgnp::testing
