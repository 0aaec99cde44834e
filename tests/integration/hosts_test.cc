// A run across several hosts: the coordinator on one, a worker on each of two others, made
// by scripts/hosts.sh as network namespaces joined by a bridge, talking DDS over their own
// addresses with configs/dds/lan.xml. The test process first moves into a network and a
// mount namespace of its own, so that the hosts it makes live in a private /run/netns and
// go when it goes, however it ends; where that is not allowed, every test says why and is
// skipped (ctest shows it as skipped). No packet can reach a real interface: the hosts'
// only link is the bridge, itself in a namespace with nothing else.
#include <sched.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "harness.h"

namespace cgnp::testing {
namespace {

using std::chrono::seconds;

std::string sandbox_error;   // why the test could not make its own namespaces, if it could not

std::string EnterSandbox() {
  auto failed = [](const std::string& what) { return what + ": " + std::strerror(errno); };
  if (::unshare(CLONE_NEWNET | CLONE_NEWNS) != 0) return failed("unshare(CLONE_NEWNET | CLONE_NEWNS)");
  if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) return failed("making / private");
  std::error_code error;
  std::filesystem::create_directories("/run/netns", error);
  if (error) return "/run/netns: " + error.message();
  if (::mount("cgnp-netns", "/run/netns", "tmpfs", 0, nullptr) != 0) return failed("a tmpfs on /run/netns");
  return "";
}

int Hosts(const std::vector<std::string>& args, const TempDir& dir) {
  std::vector<std::string> argv = {"/bin/bash", SourcePath("scripts/hosts.sh")};
  argv.insert(argv.end(), args.begin(), args.end());
  return Process(argv, dir / "hosts.log").Wait(seconds(60));
}

class HostsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!sandbox_error.empty()) GTEST_SKIP() << "no network namespaces here: " << sandbox_error;
    const int rc = Hosts({"up", "3"}, dir_);
    if (rc == 77) GTEST_SKIP() << ReadText(dir_ / "hosts.log");
    ASSERT_EQ(rc, 0) << ReadText(dir_ / "hosts.log");
  }
  void TearDown() override {
    if (sandbox_error.empty()) Hosts({"down"}, dir_);
  }

  // `argv` on host `h`, killed if this test process dies first (its parent-death signal).
  Process OnHost(int h, std::vector<std::string> argv, const std::string& log) const {
    std::vector<std::string> full = {"/usr/bin/setpriv", "--pdeathsig", "KILL", "/bin/bash",
                                     SourcePath("scripts/hosts.sh"), "run", std::to_string(h)};
    full.insert(full.end(), argv.begin(), argv.end());
    return Process(full, log);
  }
  Process Worker(int h, const std::string& id) const {
    return OnHost(h, {WorkerBinary(), "serve", "--threads", "1", "--worker-id", id, "--domain", "7"},
                  dir_ / (id + ".log"));
  }

  TempDir dir_;
};

// The run is watched on the progress topic, whose workers_alive are the workers the
// coordinator uses. This process cannot read it: its network namespace has no link to the
// hosts. So `monitor` reads it on host 0, and this process reads what it prints.
TEST_F(HostsTest, ACutOffHostsTasksMoveAndTheHostIsUsedAgainWhenItIsBack) {
  const std::string config = WriteConfig(dir_, "hosts", 1, "reassign_bound_s: 5 no_worker_timeout_s: 60", 120);
  const std::string log = dir_ / "coordinator.log", out = dir_ / "out", progress = dir_ / "monitor.out";
  Process first = Worker(1, "host1"), second = Worker(2, "host2");
  Process coordinator = OnHost(0, {CoordinatorBinary(), "train", "--config", config, "--out", out, "--domain", "7"}, log);
  Process monitor = OnHost(0, {CoordinatorBinary(), "monitor", "--json", "--domain", "7"}, progress);
  auto workers_alive = [&] { return LatestProgress(progress).value("workers_alive", -1); };
  ASSERT_TRUE(WaitFor([&] { return workers_alive() == 2 && GenerationsDone(out) >= 2; }, seconds(60)))
      << ReadText(log) << ReadText(progress);

  // Cut host 2 off: within the reassignment bound (5 s) the coordinator gives up on it (its
  // log says a task held by host 2 goes to another worker, or that host 2 is gone), its
  // tasks go to host 1 and a generation ends without it (progress is published once a
  // generation ends, and one cannot end while host 2 holds some of its tasks). Only the
  // giving up is timed: how long the generation then takes depends on the machine's load.
  const std::size_t logged_before_cut = ReadText(log).size();
  ASSERT_EQ(Hosts({"cut", "2"}, dir_), 0);
  const auto cut = std::chrono::steady_clock::now();
  const auto given_up = [&] {
    const std::string text = ReadText(log).substr(logged_before_cut);
    return text.find("held by host2") != std::string::npos || text.find("worker host2 is gone") != std::string::npos;
  };
  ASSERT_TRUE(WaitFor(given_up, seconds(30))) << ReadText(log);
  const double given_up_after = std::chrono::duration<double>(std::chrono::steady_clock::now() - cut).count();
  ASSERT_TRUE(WaitFor([&] { return workers_alive() == 1; }, seconds(30))) << ReadText(progress);
  const double moved_after = std::chrono::duration<double>(std::chrono::steady_clock::now() - cut).count();
  std::printf("host 2 given up %.2f s and a generation done without it %.2f s after the cut\n", given_up_after,
              moved_after);
  EXPECT_LE(given_up_after, 5.5) << "host 2 given up " << given_up_after << " s after the cut" << ReadText(log);
  ASSERT_TRUE(coordinator.running()) << "the run ended before host 2 came back: make it longer";

  // Mend the link: host 2 is used again, and once host 1 leaves, host 2 alone finishes.
  ASSERT_EQ(Hosts({"mend", "2"}, dir_), 0);
  const auto mended = std::chrono::steady_clock::now();
  ASSERT_TRUE(WaitFor([&] { return workers_alive() == 2; }, seconds(30))) << ReadText(log) << ReadText(progress);
  std::printf("host 2 back %.2f s after the link came up\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - mended).count());
  ASSERT_TRUE(coordinator.running()) << "the run ended before host 2 was used again: make it longer";
  first.Signal(SIGTERM);
  EXPECT_EQ(first.Wait(seconds(10)), 0) << ReadText(dir_ / "host1.log");
  ASSERT_EQ(coordinator.Wait(seconds(180)), 0) << ReadText(log);
  ASSERT_TRUE(WaitFor([&] { return LatestProgress(progress).value("phase", "") == "done"; }, seconds(10)))
      << ReadText(progress);
  EXPECT_EQ(workers_alive(), 1) << ReadText(progress);
  ExpectSameOutputs(ReadOutputs(out), InProcess(config, dir_, "hosts"));
  EXPECT_EQ(Summary(out)["workers_seen"], 2);
}

}  // namespace
}  // namespace cgnp::testing

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  cgnp::testing::sandbox_error = cgnp::testing::EnterSandbox();   // before any thread starts
  return RUN_ALL_TESTS();
}
