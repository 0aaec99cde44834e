// A rogue participant on a run's domain, with the IDL and the same QoS as the service,
// attacks a run between a real coordinator and a real worker: it hijacks the worker's id
// (before the coordinator starts, and during the run),
// tampers with the run definition (the real hash over other bytes, and a recomputed hash),
// disposes and replaces it, forges task batches that would make the worker report errors
// for the run's tasks, floods the worker's status with disposes, and forges the run's
// progress with bytes that are not UTF-8, and floods the coordinator with statuses under more
// fresh worker ids than its registry holds. The run ends exactly as in-process, without a
// single task moved or failed, the attacks are counted, and a monitor shows both progress
// records with their writers.
#include <gtest/gtest.h>

#include <thread>

#include <nlohmann/json.hpp>

#include "dds/dds_config.h"
#include "dds/messages.h"
#include "dds/topics.h"
#include "harness.h"
#include "proto/training.pb.h"
#include "util/hash.h"

namespace cgnp::testing {
namespace {

using dds::TopicKind;
using std::chrono::seconds;

// The worker ids a coordinator's registry holds at most (WorkerRegistry::kMaxWorkers).
constexpr size_t kRegistryRoom = 16384;

// The rogue's entities, on the run's domain and the loopback config.
struct Rogue {
  explicit Rogue(int domain) : participant(dds::CreateParticipant(domain)) {
    const dds_entity_t p = participant.get();
    run_topic = dds::CreateTopic(p, TopicKind::kRunDefinition);
    status_topic = dds::CreateTopic(p, TopicKind::kWorkerStatus);
    task_topic = dds::CreateTopic(p, TopicKind::kTasks);
    result_topic = dds::CreateTopic(p, TopicKind::kResults);
    progress_topic = dds::CreateTopic(p, TopicKind::kProgress);
    run_reader = dds::CreateReader(p, run_topic.get(), TopicKind::kRunDefinition);
    run_writer = dds::CreateWriter(p, run_topic.get(), TopicKind::kRunDefinition);
    status_reader = dds::CreateReader(p, status_topic.get(), TopicKind::kWorkerStatus);
    status_writer = dds::CreateWriter(p, status_topic.get(), TopicKind::kWorkerStatus);
    // In the honest worker's own task partition, where the coordinator writes its tasks.
    task_writer = dds::CreateWriter(p, task_topic.get(), TopicKind::kTasks, dds::TaskPartition("honest"));
    result_writer = dds::CreateWriter(p, result_topic.get(), TopicKind::kResults);
    progress_writer = dds::CreateWriter(p, progress_topic.get(), TopicKind::kProgress);
  }

  dds::Entity participant;
  dds::Entity run_topic, status_topic, task_topic, result_topic, progress_topic;
  dds::Entity run_reader, run_writer, status_reader, status_writer, task_writer, result_writer, progress_writer;
};

// `run` with another evaluation seed, its hash recomputed (anyone can) unless `keep_hash`.
dds::RunDefinitionMsg Tampered(dds::RunDefinitionMsg run, bool keep_hash) {
  pb::RunDefinition definition;
  EXPECT_TRUE(definition.ParseFromString(run.definition));
  definition.set_evaluation_seed(definition.evaluation_seed() + 1);
  run.definition = definition.SerializeAsString();
  if (!keep_hash) run.content_hash = Fnv1a64(run.definition);
  return run;
}

// Waits for a sample with data (a build fingerprint) from `take`; `out` is the last one.
template <typename Msg, typename Take>
bool WaitForData(Msg& out, Take take) {
  return WaitFor([&] {
    for (Msg& m : take())
      if (m.alive && !m.build_fingerprint.empty()) out = m;
    return !out.build_fingerprint.empty();
  }, seconds(60));
}

void Attack(Rogue& rogue, const dds::RunDefinitionMsg& run, const dds::WorkerStatusMsg& honest,
            const std::string& worker_log) {
  // Hijack: the honest worker's status, fingerprint and all, from another participant, then
  // results under its id.
  dds::Write(rogue.status_writer.get(), honest);
  std::vector<dds::ResultMsg> forged;
  for (std::uint64_t id = 0; id < 200; ++id) forged.push_back({id, true, 1000.0, "", 0.01, {}});
  dds::Write(rogue.result_writer.get(), dds::ResultBatchMsg{run.run_id, "honest", forged});
  // Tampering, dispose and replacement of the run definition.
  dds::Write(rogue.run_writer.get(), Tampered(run, true));
  // The worker's reader keeps the last sample of each run: written at once, the next one could
  // replace this one before the worker reads it, and only the publisher check would be seen.
  WaitFor([&] { return FileContains(worker_log, "its bytes hash to"); }, seconds(20));
  dds::Write(rogue.run_writer.get(), Tampered(run, false));
  dds::Dispose(rogue.run_writer.get(), run);
  dds::RunDefinitionMsg garbage = run;
  garbage.definition = "\xff\xff\xff";
  garbage.content_hash = Fnv1a64(garbage.definition);
  dds::Write(rogue.run_writer.get(), garbage);
  // Forged errors: empty genomes for the run's tasks, three times over (within the worker's
  // capacity, 32), and one batch beyond it.
  for (std::uint64_t size : {16, 16, 16, 1000}) {
    dds::TaskBatchMsg batch{"honest", run.run_id, run.content_hash, {}};
    for (std::uint64_t id = 0; id < size; ++id) batch.tasks.push_back({id, {}});
    dds::Write(rogue.task_writer.get(), batch);
  }
  // Forged progress under the run's id, with bytes that are not UTF-8.
  dds::Write(rogue.progress_writer.get(),
             dds::Progress{.run_id = run.run_id, .name = "forged \xff\xfe", .phase = "done", .generation = 999});
  // A flood of statuses under fresh worker ids (of another build), 100 more than the
  // coordinator's registry has room for.
  dds::WorkerStatusMsg fake = honest;
  fake.build_fingerprint = "rogue build";
  for (size_t i = 0; i < kRegistryRoom + 100; ++i) {
    fake.worker_id = "fake-" + std::to_string(i);
    dds::Write(rogue.status_writer.get(), fake);
  }
  // A flood of status disposes and re-registrations under the worker's id, for half a second.
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
  while (std::chrono::steady_clock::now() < end) {
    dds::Dispose(rogue.status_writer.get(), honest);
    dds::Write(rogue.status_writer.get(), honest);
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
}

TEST(RogueParticipantTest, ChangesNothingInTheRunAndIsCounted) {
  TempDir dir;
  const int domain = TestDomain();
  // A 5 s bound: a task moved would be the attack's doing, not a slow machine's.
  const std::string config = WriteConfig(dir, "rogue", 1, "reassign_bound_s: 5 no_worker_timeout_s: 60", 20);
  dds::SelectDdsConfig(LoopbackConfig());
  Rogue rogue(domain);

  Process worker(WorkerCommand(domain, {"--worker-id", "honest"}), dir / "worker.log");
  dds::WorkerStatusMsg honest;
  ASSERT_TRUE(WaitForData(honest, [&] { return dds::TakeWorkerStatus(rogue.status_reader.get()); }));
  // Advertised before the coordinator starts, the rogue's copy may be the first it sees; the
  // participant with a task reader in the worker's partition takes the id all the same.
  dds::Write(rogue.status_writer.get(), honest);
  Process coordinator(TrainCommand(config, dir / "out", domain), dir / "coordinator.log");
  dds::RunDefinitionMsg run;
  ASSERT_TRUE(WaitForData(run, [&] { return dds::TakeRunDefinitions(rogue.run_reader.get()); }));
  ASSERT_TRUE(WaitFor([&] { return GenerationsDone(dir / "out") >= 1; }, seconds(60)));
  Attack(rogue, run, honest, dir / "worker.log");

  Process monitor({CoordinatorBinary(), "monitor", "--once", "--json", "--timeout", "10", "--domain",
                   std::to_string(domain), "--dds-config", LoopbackConfig()},
                  dir / "monitor.json");
  ASSERT_EQ(monitor.Wait(seconds(30)), 0) << ReadText(dir / "monitor.json");
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(dir / "coordinator.log");

  const nlohmann::json rows = nlohmann::json::parse(ReadText(dir / "monitor.json"));
  std::set<std::string> writers;
  for (const nlohmann::json& row : rows)
    if (row["run_id"] == run.run_id) writers.insert(row["writer"].get<std::string>());
  EXPECT_EQ(writers.size(), 2u) << "the run's record and the forged one, each with its writer: " << rows.dump();

  const nlohmann::json dispatch = Summary(dir / "out")["dispatch"];
  EXPECT_GE(dispatch["impostor_statuses"], 2) << dispatch.dump();
  EXPECT_GE(dispatch["impostor_results"], 200);
  EXPECT_GE(dispatch["run_definition_reasserts"], 1);
  EXPECT_GE(dispatch["registry_full_statuses"], 90) << "the fake ids beyond the registry's room (16384)";
  EXPECT_LE(CountInFile(dir / "coordinator.log", "the most there is room for"), 10) << "rate-limited";
  EXPECT_EQ(dispatch["failed_results"], 0) << "no forged task made the worker fail";
  EXPECT_EQ(dispatch["reassignments"], 0) << "no task taken from the live worker";
  const std::string worker_log = dir / "worker.log";
  EXPECT_TRUE(FileContains(worker_log, "its bytes hash to")) << ReadText(worker_log);
  EXPECT_TRUE(FileContains(worker_log, "published by another participant than the run's"));
  EXPECT_TRUE(FileContains(worker_log, "is another participant's"));
  EXPECT_TRUE(FileContains(worker_log, "beyond the capacity 32"));

  ExpectSameOutputs(ReadOutputs(dir / "out"), InProcess(config, dir, "rogue"));
}

}  // namespace
}  // namespace cgnp::testing
