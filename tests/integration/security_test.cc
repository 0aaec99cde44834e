// Runs under DDS Security (scripts/security.sh, on loopback): a secured run completes; a
// participant whose identity the run's CA did not sign gets no task and gets no result in;
// a participant the permissions do not allow to read progress cannot.
#include <gtest/gtest.h>

#include <cstdlib>
#include <thread>

#include "dds/messages.h"
#include "dds/topics.h"
#include "harness.h"

namespace cgnp::testing {
namespace {

using std::chrono::seconds;

// CYCLONEDDS_URI for identity `name` of the security folder `security`, on loopback.
std::string SecuredUri(const std::string& security, const std::string& name) {
  return "file://" + LoopbackConfig() + ",file://" + security + "/" + name + ".xml";
}

class SecurityTest : public ::testing::Test {
 protected:
  void SetUp() override { MakeIdentities(security_, {"coordinator", "worker1", "worker2", "monitor", "guest"}); }

  void MakeIdentities(const std::string& folder, const std::vector<std::string>& names) {
    std::vector<std::string> argv = {"/bin/bash", SourcePath("scripts/security.sh"), folder};
    argv.insert(argv.end(), names.begin(), names.end());
    ASSERT_EQ(Process(argv, dir_ / "security.log").Wait(seconds(120)), 0) << ReadText(dir_ / "security.log");
  }

  // `argv` with CYCLONEDDS_URI set to identity `name` of `folder` (no --dds-config).
  Process As(const std::string& folder, const std::string& name, std::vector<std::string> argv,
             const std::string& log) const {
    argv.insert(argv.begin(), {"/usr/bin/env", "CYCLONEDDS_URI=" + SecuredUri(folder, name)});
    return Process(argv, log);
  }
  Process Worker(const std::string& folder, const std::string& name) const {
    return As(folder, name, {WorkerBinary(), "serve", "--threads", "1", "--worker-id", name, "--domain", Domain()},
              dir_ / (name + ".log"));
  }
  Process Coordinator(const std::string& config, const std::string& out) const {
    return As(security_, "coordinator", {CoordinatorBinary(), "train", "--config", config, "--out", out, "--domain", Domain()},
              dir_ / "coordinator.log");
  }
  std::string Domain() const { return std::to_string(TestDomain()); }

  TempDir dir_;
  const std::string security_ = dir_ / "security";
};

TEST_F(SecurityTest, ASecuredRunCompletesAndMatchesTheInProcessRun) {
  const std::string config = WriteConfig(dir_, "secured");
  Process w1 = Worker(security_, "worker1"), w2 = Worker(security_, "worker2");
  Process coordinator = Coordinator(config, dir_ / "out");
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(dir_ / "coordinator.log");
  ExpectSameOutputs(ReadOutputs(dir_ / "out"), InProcess(config, dir_, "secured"));
  EXPECT_EQ(Summary(dir_ / "out")["workers_seen"], 2);
}

TEST_F(SecurityTest, AnIdentityOfAnotherCaGetsNoTaskAndNoResultIn) {
  const std::string rogue = dir_ / "rogue";   // a CA of its own, and permissions it signed itself
  MakeIdentities(rogue, {"worker-rogue"});
  const std::string config = WriteConfig(dir_, "guarded", 1, "reassign_bound_s: 1 no_worker_timeout_s: 60", 30);
  Process intruder = Worker(rogue, "worker-rogue");
  Process honest = Worker(security_, "worker1");
  const std::string log = dir_ / "coordinator.log";
  Process coordinator = Coordinator(config, dir_ / "out");
  // The run's id from its definition, read as the monitor, which may read that topic. The
  // participant is gone on return, and with it the domain it made with this identity, so
  // the one made below has the rogue's (were it the monitor's, making the result writer
  // would fail: the monitor may not publish).
  ::setenv("CYCLONEDDS_URI", SecuredUri(security_, "monitor").c_str(), 1);
  const std::string run_id = PublishedRun(TestDomain(), seconds(60)).run_id;
  ASSERT_FALSE(run_id.empty()) << ReadText(log);

  // From this process, as the rogue identity: results for the run's first 500 tasks, every
  // fitness absurd, over and over until the run ends.
  ::setenv("CYCLONEDDS_URI", SecuredUri(rogue, "worker-rogue").c_str(), 1);
  dds::Entity participant = dds::CreateParticipant(TestDomain());
  dds::Entity topic = dds::CreateTopic(participant.get(), dds::TopicKind::kResults);
  dds::Entity writer = dds::CreateWriter(participant.get(), topic.get(), dds::TopicKind::kResults);
  dds::ResultBatchMsg forged{run_id, "worker1", {}};
  for (std::uint64_t id = 1; id <= 500; ++id) forged.results.push_back({id, true, 1e9, "", 0.001, {}});
  while (coordinator.running()) {
    dds::Write(writer.get(), forged);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(coordinator.Wait(seconds(5)), 0) << ReadText(log);
  ExpectSameOutputs(ReadOutputs(dir_ / "out"), InProcess(config, dir_, "guarded"));
  const nlohmann::json summary = Summary(dir_ / "out");
  EXPECT_EQ(summary["workers_seen"], 1);
  for (const char* counter : {"duplicate_results", "unknown_task_results", "foreign_run_results", "malformed_results",
                              "unsolicited_results", "impostor_results"})
    EXPECT_EQ(summary["dispatch"][counter], 0) << counter;
  EXPECT_FALSE(FileContains(log, "worker-rogue"));
  EXPECT_FALSE(FileContains(dir_ / "worker-rogue.log", "learned run"));
  EXPECT_TRUE(intruder.running());   // it tried the whole time
}

TEST_F(SecurityTest, OnlyAPermittedMonitorReadsProgress) {
  const std::string config = WriteConfig(dir_, "watched", 1, "reassign_bound_s: 1", 60);
  Process w1 = Worker(security_, "worker1");
  Process coordinator = Coordinator(config, dir_ / "out");
  ASSERT_TRUE(WaitFor([&] { return GenerationsDone(dir_ / "out") >= 1; }, seconds(60)));
  auto monitor = [&](const std::string& name) {
    return As(security_, name,
              {CoordinatorBinary(), "monitor", "--once", "--json", "--timeout", "20", "--domain", Domain()},
              dir_ / (name + "_monitor.out"));
  };
  Process permitted = monitor("monitor");
  ASSERT_EQ(permitted.Wait(seconds(60)), 0) << ReadText(dir_ / "monitor_monitor.out");
  const nlohmann::json runs = nlohmann::json::parse(ReadText(dir_ / "monitor_monitor.out"));
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0]["name"], "watched");
  Process refused = monitor("guest");
  EXPECT_NE(refused.Wait(seconds(60)), 0);
  EXPECT_TRUE(FileContains(dir_ / "guest_monitor.out", "Not Allowed By Security")) << ReadText(dir_ / "guest_monitor.out");
  EXPECT_FALSE(FileContains(dir_ / "guest_monitor.out", "watched"));
  EXPECT_EQ(coordinator.Wait(seconds(120)), 0);
}

}  // namespace
}  // namespace cgnp::testing
