// A rogue participant floods a real worker with what would fill its memory: task batches of
// 32 MiB (one task each, beyond the sample size a worker takes), run definitions of 8 MiB,
// batches just under the sample size (more genomes than a worker holds), and definitions
// under more run ids than a worker knows. The worker's peak resident memory (VmHWM) stays
// under the 512 MB of issue 13, it counts what it dropped in its status, and a run it serves
// afterwards shows the count in `monitor --json` (worker_samples_dropped).
//
// Before the bounds of dds/sample_limits.h the same flood held every 32 MiB batch, waiting
// for a definition that never came (the issue saw one worker at 880 MB).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "dds/dds_config.h"
#include "dds/messages.h"
#include "dds/sample_limits.h"
#include "dds/topics.h"
#include "harness.h"
#include "util/hash.h"

namespace cgnp::testing {
namespace {

using dds::TopicKind;
using std::chrono::seconds;

constexpr long kBoundKiB = 512 * 1024;

// VmHWM of `pid` in KiB (the peak resident set), or -1.
long PeakRssKiB(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

// A writer on `topic` that gives up on a blocked write after 200 ms rather than the service's
// 10 s: the worker's full readers hold the flood back, and the test keeps its pace.
dds::Entity ImpatientWriter(dds_entity_t participant, dds_entity_t topic, const std::string& partition) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(200));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  if (!partition.empty()) dds_qset_partition1(qos, partition.c_str());
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  return dds::Entity(dds::Check(writer, "creating the rogue's writer"));
}

bool Matched(dds_entity_t writer) {
  dds_publication_matched_status_t st{};
  return dds_get_publication_matched_status(writer, &st) == 0 && st.current_count > 0;
}

// Writes `msg`; a write the worker's flow control refuses in time is simply not sent.
template <typename Msg>
void Send(dds_entity_t writer, const Msg& msg) {
  try {
    dds::Write(writer, msg);
  } catch (const std::exception&) {
  }
}

dds::TaskBatchMsg Batch(const std::string& run_id, std::size_t genes) {
  return {"honest", run_id, 1, {{1, std::vector<double>(genes, 0.5)}}};
}

dds::RunDefinitionMsg Definition(const std::string& run_id, const dds::WorkerStatusMsg& worker, std::size_t bytes) {
  dds::RunDefinitionMsg run{run_id, 0, worker.build_fingerprint, worker.protocol_version, std::string(bytes, 'x')};
  run.content_hash = Fnv1a64(run.definition);
  return run;
}

// The largest worker_samples_dropped any record `monitor --json` printed into `log` holds.
std::uint64_t MaxWorkerDropsShown(const std::string& log) {
  const std::string text = ReadText(log), key = "\"worker_samples_dropped\":";
  std::uint64_t best = 0;
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
    std::size_t from = at + key.size();
    while (from < text.size() && text[from] == ' ') ++from;
    best = std::max<std::uint64_t>(best, std::strtoull(text.c_str() + from, nullptr, 10));
  }
  return best;
}

TEST(WorkerMemoryTest, AFloodOfOversizedSamplesLeavesTheWorkerUnder512MB) {
  TempDir dir;
  const int domain = TestDomain();
  dds::SelectDdsConfig(LoopbackConfig());
  dds::Entity participant = dds::CreateParticipant(domain);
  const dds_entity_t p = participant.get();
  dds::Entity run_topic = dds::CreateTopic(p, TopicKind::kRunDefinition);
  dds::Entity task_topic = dds::CreateTopic(p, TopicKind::kTasks);
  dds::Entity status_topic = dds::CreateTopic(p, TopicKind::kWorkerStatus);
  dds::Entity status_reader = dds::CreateReader(p, status_topic.get(), TopicKind::kWorkerStatus);
  dds::Entity task_writer = ImpatientWriter(p, task_topic.get(), dds::TaskPartition("honest"));
  dds::Entity run_writer = ImpatientWriter(p, run_topic.get(), "");

  Process worker(WorkerCommand(domain, {"--worker-id", "honest"}), dir / "worker.log");
  dds::WorkerStatusMsg status;
  ASSERT_TRUE(WaitFor([&] {
    for (const dds::WorkerStatusMsg& s : dds::TakeWorkerStatus(status_reader.get()))
      if (s.alive && !s.build_fingerprint.empty()) status = s;
    return !status.build_fingerprint.empty();
  }, seconds(60))) << ReadText(dir / "worker.log");
  ASSERT_TRUE(WaitFor([&] { return Matched(task_writer.get()) && Matched(run_writer.get()); },
                      seconds(30)));
  const long idle_kib = PeakRssKiB(worker.pid());

  const auto started = std::chrono::steady_clock::now();
  // Beyond the sample size: 20 batches of 32 MiB, 4 definitions of 8 MiB.
  for (int i = 0; i < 20; ++i) Send(task_writer.get(), Batch("rogue-big-" + std::to_string(i), 4u << 20));
  for (int i = 0; i < 4; ++i) Send(run_writer.get(), Definition("rogue-def-" + std::to_string(i), status, 8u << 20));
  // Just under it: 40 batches of a 4 MB genome, 10 times what a worker holds (16 of them).
  const std::size_t near = (dds::kMaxSampleBytes - dds::TaskBatchBytes(1, 0)) / sizeof(double);
  for (int i = 0; i < 40; ++i) Send(task_writer.get(), Batch("rogue-near-" + std::to_string(i), near));
  // More runs than a worker knows (64), with definitions that hash right but do not parse.
  for (int i = 0; i < 100; ++i) Send(run_writer.get(), Definition("rogue-run-" + std::to_string(i), status, 1000));
  const double flood_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  // The worker says what it dropped: the batches beyond its genome bound, the runs beyond 64.
  // It reads the flood first (about 160 MB): 15-20 s on a quiet machine, under the sanitizers
  // or a load of 8 or more beyond 30 s (failed so four times), hence 90 s.
  ASSERT_TRUE(WaitFor([&] {
    for (const dds::WorkerStatusMsg& s : dds::TakeWorkerStatus(status_reader.get()))
      if (s.alive && !s.build_fingerprint.empty()) status = s;
    return status.drops.find("too many runs") != std::string::npos &&
           status.drops.find("excess") != std::string::npos;
  }, seconds(90))) << status.drops << "\n" << ReadText(dir / "worker.log");
  EXPECT_TRUE(FileContains(dir / "worker.log", "oversize")) << "Cyclone's MaxSampleSize dropped the 32 MiB samples";

  // The rogue's runs go with its writer (they hold the worker's 64 places), then a run served
  // afterwards shows what the worker dropped, live, beside the coordinator's own counters.
  run_writer.Reset();
  const std::string config = WriteConfig(dir, "memory", 1, "reassign_bound_s: 5 no_worker_timeout_s: 60", 1, 8);
  Process monitor({CoordinatorBinary(), "monitor", "--json", "--domain", std::to_string(domain), "--dds-config",
                   LoopbackConfig()},
                  dir / "monitor.json");
  Process coordinator(TrainCommand(config, dir / "out", domain), dir / "coordinator.log");
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(dir / "coordinator.log");
  EXPECT_TRUE(WaitFor([&] { return MaxWorkerDropsShown(dir / "monitor.json") >= status.samples_dropped; }, seconds(10)))
      << ReadText(dir / "monitor.json");
  monitor.Signal(SIGINT);
  monitor.Wait(seconds(10));
  ASSERT_TRUE(worker.running()) << ReadText(dir / "worker.log");

  const long peak_kib = PeakRssKiB(worker.pid());   // a high-water mark: the flood's peak
  std::printf("worker peak RSS (VmHWM): %.1f MiB (%.1f MiB before the flood), a %.1f s flood; dropped: %s\n",
              peak_kib / 1024.0, idle_kib / 1024.0, flood_s, status.drops.c_str());
  EXPECT_GT(peak_kib, 0);
  EXPECT_LT(peak_kib, kBoundKiB) << "VmHWM " << peak_kib << " KiB";
}

}  // namespace
}  // namespace cgnp::testing
