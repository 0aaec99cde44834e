// A rogue participant on the run's domain sends malformed samples while a run goes on: a
// result for a task never issued, a result with a fitness that is not a number, results for
// a run that does not exist, results claiming to come from the honest worker, and tasks of
// the run with a genome of the wrong length (which the worker drops: the run is not the
// rogue's). They are rejected and counted, and the run ends exactly as in-process.
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "dds/dds_config.h"
#include "dds/messages.h"
#include "dds/topics.h"
#include "harness.h"

namespace cgnp::testing {
namespace {

using std::chrono::seconds;

TEST(MalformedSamplesTest, AreRejectedAndCountedWhileTheRunFinishesCorrectly) {
  TempDir dir;
  const int domain = TestDomain();
  const std::string config = SourcePath("configs/smoke.textproto");
  dds::SelectDdsConfig(LoopbackConfig());
  dds::Entity participant = dds::CreateParticipant(domain);
  using dds::TopicKind;
  dds::Entity result_topic = dds::CreateTopic(participant.get(), TopicKind::kResults);
  dds::Entity result_writer = dds::CreateWriter(participant.get(), result_topic.get(), TopicKind::kResults);
  dds::Entity task_topic = dds::CreateTopic(participant.get(), TopicKind::kTasks);
  // In the honest worker's own task partition, where the coordinator writes its tasks.
  dds::Entity task_writer = dds::CreateWriter(participant.get(), task_topic.get(), TopicKind::kTasks,
                                              dds::TaskPartition("honest"));

  Process worker(WorkerCommand(domain, {"--worker-id", "honest"}), dir / "worker.log");
  Process coordinator(TrainCommand(config, dir / "out", domain), dir / "coordinator.log");
  const dds::RunDefinitionMsg run = PublishedRun(domain, seconds(60));
  ASSERT_FALSE(run.run_id.empty()) << ReadText(dir / "coordinator.log");
  // Wait until the run is under way before interfering.
  ASSERT_TRUE(WaitFor([&] { return GenerationsDone(dir / "out") >= 1; }, seconds(60)));

  dds::ResultMsg never_issued{999999999, true, 1.0, "", 0.01, {}};
  dds::ResultMsg not_a_number{3, true, std::nan(""), "", 0.01, {}};
  dds::Write(result_writer.get(), dds::ResultBatchMsg{run.run_id, "rogue", {never_issued, not_a_number}});
  dds::Write(result_writer.get(), dds::ResultBatchMsg{"no-such-run", "rogue", {never_issued}});
  dds::ResultMsg forged{1, true, 1e9, "", 0.01, {}};
  dds::Write(result_writer.get(), dds::ResultBatchMsg{run.run_id, "honest", {forged}});
  dds::Write(task_writer.get(), dds::TaskBatchMsg{"honest", run.run_id, run.content_hash, {{888888888, {1.0, 2.0}}}});

  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(dir / "coordinator.log");
  const nlohmann::json dispatch = nlohmann::json::parse(ReadText(dir / "out/summary.json"))["dispatch"];
  EXPECT_GE(dispatch["unknown_task_results"], 1);   // the never-issued one
  EXPECT_GE(dispatch["foreign_run_results"], 1);
  EXPECT_GE(dispatch["malformed_results"], 1);
  EXPECT_GE(dispatch["impostor_results"], 1);   // claims to be "honest", from another participant
  // The rogue's task batch is not the run publisher's: the worker drops it unanswered.
  EXPECT_TRUE(FileContains(dir / "worker.log", "is another participant's")) << ReadText(dir / "worker.log");

  Process reference({CoordinatorBinary(), "train", "--config", config, "--out", dir / "ref", "--in-process"},
                    dir / "ref.log");
  ASSERT_EQ(reference.Wait(seconds(120)), 0);
  const RunOutputs a = ReadOutputs(dir / "out"), b = ReadOutputs(dir / "ref");
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.generations, b.generations);
  EXPECT_EQ(a.summary, b.summary);
}

}  // namespace
}  // namespace cgnp::testing
