// Tests of `cgnp-worker serve`: the real worker (CGNP_WORKER_BIN) runs as a child process in
// its own process group, and the test talks to it over real DDS on loopback only
// (configs/dds/loopback.xml, for the worker and for this process). Each test has its own DDS
// domain, so that ctest -j can run them at once; the group is killed on the way out, failed
// or not. Every wait is on DDS events (a waitset) or the child's exit, with generous
// deadlines.
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cgnp.h"
#include "cgnp/genome.h"
#include "cgnp/network_io.h"
#include "dds/entity.h"
#include "dds/messages.h"
#include "dds/topics.h"
#include "proto/training.pb.h"
#include "scenarios/evaluation.h"
#include "scenarios/scenario_config.h"
#include "command_runner.h"
#include "util/build_info.h"
#include "util/child_process.h"
#include "util/hash.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// This file's DDS domains, one per test (other test files use others).
constexpr int kServeDomain = 64;
constexpr int kCrashDomain = 65;
constexpr int kSwitchesDomain = 66;

const std::string kSourceDir = CGNP_SOURCE_DIR;
const std::string kLoopback = kSourceDir + "/configs/dds/loopback.xml";
const std::string kNetworkFile = kSourceDir + "/configs/networks/pong_keeper.textproto";
const std::string kScenarioFile = kSourceDir + "/configs/scenarios/goal_defending.textproto";

// --- The worker process -------------------------------------------------------------------

// `cgnp-worker serve ARGS` in a process group of its own, stdout and stderr in `log`. The
// group is killed (and continued, should it be stopped) when the object goes.
class WorkerProcess {
 public:
  WorkerProcess(const std::vector<std::string>& args, const fs::path& log)
      : child_(Argv(args), ChildOptions{.stdout_path = log.string(), .stderr_path = kSameAsStdout, .process_group = 0}) {}

  pid_t pid() const { return child_.pid(); }
  void Signal(int signal) const { ::kill(child_.pid(), signal); }

  // The exit status (128 + the signal that ended it) once the process ended, waiting up to
  // `timeout`; nothing if it still runs.
  std::optional<int> WaitExit(Clock::duration timeout) { return child_.WaitUntil(Clock::now() + timeout); }

 private:
  static std::vector<std::string> Argv(const std::vector<std::string>& args) {
    std::vector<std::string> argv{CGNP_WORKER_BIN, "serve"};
    argv.insert(argv.end(), args.begin(), args.end());
    return argv;
  }

  ChildProcess child_;
};

// --- A run ----------------------------------------------------------------------------------

struct TestRun {
  pb::RunDefinition definition;
  std::unique_ptr<Network> network;   // the template
  dds::RunDefinitionMsg msg;
};

// The pong keeper in goal defending with 20 shots, evaluation seed 1.
TestRun MakeRun(const std::string& run_id) {
  TestRun run;
  const pb::Network network = ParseNetworkText(ReadFile(kNetworkFile), kNetworkFile);
  pb::Scenario scenario = LoadScenario(kScenarioFile);
  scenario.mutable_goal_defending()->set_shots(20);
  run.network = BuildNetwork(network, BuildContext{kNetworkFile, "", DirectoryOf(kNetworkFile), 0});
  run.definition.set_run_id(run_id);
  run.definition.set_name("worker service test");
  *run.definition.mutable_network() = network;
  *run.definition.mutable_scenario() = scenario;
  run.definition.set_evaluation_seed(1);
  run.definition.set_genome_length(static_cast<int>(ListGenes(*run.network).size()));
  run.msg.run_id = run_id;
  run.msg.definition = run.definition.SerializeAsString();
  run.msg.content_hash = Fnv1a64(run.msg.definition);
  run.msg.build_fingerprint = kBuildFingerprint;
  run.msg.protocol_version = cgnp_WIRE_PROTOCOL_VERSION;
  return run;
}

// A valid genome other than the template's own: gene i takes allele (i * step + offset) of
// its set.
Genome OtherGenome(const Network& network, std::uint64_t step, std::uint64_t offset) {
  Genome genome;
  std::uint64_t i = 0;
  for (const GeneInfo& gene : ListGenes(network)) genome.push_back(gene.alleles.value((i++ * step + offset) % gene.alleles.size()));
  return genome;
}

// --- The test's side of DDS -----------------------------------------------------------------

struct Received {
  std::string run_id;
  std::string worker_id;
  dds::ResultMsg result;
};

// The coordinator's end: writes run definitions and tasks, reads statuses and results.
class Peer {
 public:
  explicit Peer(int domain) {
    using dds::TopicKind;
    participant_ = dds::CreateParticipant(domain);
    const dds_entity_t p = participant_.get();
    definition_topic_ = dds::CreateTopic(p, TopicKind::kRunDefinition);
    task_topic_ = dds::CreateTopic(p, TopicKind::kTasks);
    result_topic_ = dds::CreateTopic(p, TopicKind::kResults);
    status_topic_ = dds::CreateTopic(p, TopicKind::kWorkerStatus);
    definition_writer_ = dds::CreateWriter(p, definition_topic_.get(), TopicKind::kRunDefinition);
    // Every worker's task partition (a wildcard): batches are told apart by worker id.
    task_writer_ = dds::CreateWriter(p, task_topic_.get(), TopicKind::kTasks, dds::TaskPartition("*"));
    result_reader_ = dds::CreateReader(p, result_topic_.get(), TopicKind::kResults);
    status_reader_ = dds::CreateReader(p, status_topic_.get(), TopicKind::kWorkerStatus);
    waitset_ = dds::Entity(dds::Check(dds_create_waitset(p), "waitset"));
    result_condition_ = dds::Entity(dds::Check(dds_create_readcondition(result_reader_.get(), DDS_ANY_STATE), "rc"));
    status_condition_ = dds::Entity(dds::Check(dds_create_readcondition(status_reader_.get(), DDS_ANY_STATE), "rc"));
    dds::Check(dds_set_status_mask(task_writer_.get(), DDS_PUBLICATION_MATCHED_STATUS), "status mask");
    for (dds_entity_t e : {result_condition_.get(), status_condition_.get(), task_writer_.get()})
      dds::Check(dds_waitset_attach(waitset_.get(), e, e), "attach");
  }

  void Publish(const dds::RunDefinitionMsg& msg) { dds::Write(definition_writer_.get(), msg); }
  void Send(const dds::TaskBatchMsg& batch) { dds::Write(task_writer_.get(), batch); }

  // Handles DDS events until `done()` holds (true) or the deadline passes (false).
  bool WaitUntil(const std::function<bool()>& done, Clock::duration timeout = 20s) {
    const Clock::time_point deadline = Clock::now() + timeout;
    for (;;) {
      Drain();
      if (done()) return true;
      const Clock::time_point now = Clock::now();
      if (now >= deadline) return false;
      dds_attach_t triggered[4];
      dds_waitset_wait(waitset_.get(), triggered, 4,
                       std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - now).count());
    }
  }

  int TaskReadersMatched() {
    dds_publication_matched_status_t status{};
    dds_get_publication_matched_status(task_writer_.get(), &status);
    return static_cast<int>(status.current_count);
  }

  // Every alive status sample of `worker_id` so far, oldest first.
  std::vector<dds::WorkerStatusMsg> StatusesOf(const std::string& worker_id) const {
    std::vector<dds::WorkerStatusMsg> out;
    for (const auto& s : statuses_)
      if (s.alive && s.worker_id == worker_id) out.push_back(s);
    return out;
  }
  // The first alive status of the process `pid`.
  std::optional<dds::WorkerStatusMsg> StatusOfPid(int pid) const {
    for (const auto& s : statuses_)
      if (s.alive && s.pid == pid) return s;
    return std::nullopt;
  }
  bool Disposed(const std::string& worker_id) const { return disposed_.count(worker_id) > 0; }
  bool NotAlive(const std::string& worker_id) const {
    for (const auto& s : statuses_)
      if (!s.alive && s.worker_id == worker_id) return true;
    return false;
  }
  const std::vector<Received>& results() const { return results_; }

 private:
  void Drain() {
    TaskReadersMatched();   // resets the writer's trigger
    // Disposed instances first (raw, to tell disposal from a writer that went).
    for (;;) {
      void* samples[16] = {nullptr};
      dds_sample_info_t infos[16];
      const dds_return_t n = dds_take_mask(status_reader_.get(), samples, infos, 16, 16,
                                           DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_NOT_ALIVE_DISPOSED_INSTANCE_STATE);
      if (n <= 0) break;
      for (dds_return_t i = 0; i < n; ++i) {
        const auto* s = static_cast<const cgnp_WorkerStatus*>(samples[i]);
        if (s->worker_id) disposed_.insert(s->worker_id);
        dds::WorkerStatusMsg m;
        m.worker_id = s->worker_id ? s->worker_id : "";
        m.alive = false;
        statuses_.push_back(m);
      }
      dds_return_loan(status_reader_.get(), samples, n);
    }
    for (auto& s : dds::TakeWorkerStatus(status_reader_.get())) statuses_.push_back(std::move(s));
    for (auto& batch : dds::TakeResultBatches(result_reader_.get()))
      for (auto& r : batch.results) results_.push_back(Received{batch.run_id, batch.worker_id, std::move(r)});
  }

  dds::Entity participant_;
  dds::Entity definition_topic_, task_topic_, result_topic_, status_topic_;
  dds::Entity definition_writer_, task_writer_, result_reader_, status_reader_;
  dds::Entity waitset_, result_condition_, status_condition_;
  std::vector<dds::WorkerStatusMsg> statuses_;
  std::set<std::string> disposed_;
  std::vector<Received> results_;
};

// --- Fixture ----------------------------------------------------------------------------------

std::string DescribeExit(const std::optional<int>& status) {
  if (!status) return "still running";
  if (*status > 128) return std::string("killed by ") + strsignal(*status - 128);
  return "exit " + std::to_string(*status);
}

class WorkerServiceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Loopback only, for this process's participants and (inherited, and given as
    // --dds-config too) the worker's.
    ASSERT_TRUE(fs::is_regular_file(kLoopback)) << kLoopback;
    ::setenv("CYCLONEDDS_URI", ("file://" + kLoopback).c_str(), 1);
  }

  void TearDown() override {
    worker_.reset();   // kills the group, failed or not
    if (HasFailure()) std::cerr << "--- worker log ---\n" << Log() << "------------------\n";
  }

  void StartWorker(int domain, std::vector<std::string> args) {
    args.insert(args.end(), {"--domain", std::to_string(domain), "--dds-config", kLoopback});
    worker_ = std::make_unique<WorkerProcess>(args, dir_ / "worker.log");
  }

  std::string Log() const {
    std::ifstream in(dir_ / "worker.log");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  // Waits for the worker's first status and for the task writer to reach its reader;
  // returns the status.
  dds::WorkerStatusMsg WaitForWorker(Peer& peer) {
    std::optional<dds::WorkerStatusMsg> status;
    EXPECT_TRUE(peer.WaitUntil([&] { return (status = peer.StatusOfPid(worker_->pid())).has_value(); }))
        << "no status from the worker";
    if (!status) return {};
    EXPECT_TRUE(peer.WaitUntil([&] { return peer.TaskReadersMatched() > 0; })) << "the task reader never matched";
    return *status;
  }

  testing::TempDir temp_;
  const fs::path& dir_ = temp_.path();
  std::unique_ptr<WorkerProcess> worker_;
};

std::map<std::uint64_t, std::vector<Received>> ByTask(const std::vector<Received>& results) {
  std::map<std::uint64_t, std::vector<Received>> out;
  for (const Received& r : results) out[r.result.task_id].push_back(r);
  return out;
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// --- Tests ------------------------------------------------------------------------------------

TEST_F(WorkerServiceTest, EvaluatesTasksLikeInProcessAndStopsOnSigterm) {
  Peer peer(kServeDomain);
  StartWorker(kServeDomain, {"--threads", "2"});
  const TestRun run = MakeRun("serve-test");
  peer.Publish(run.msg);

  const dds::WorkerStatusMsg status = WaitForWorker(peer);
  ASSERT_FALSE(status.worker_id.empty());
  EXPECT_TRUE(Contains(status.worker_id, ":" + std::to_string(worker_->pid()) + ":")) << status.worker_id;
  EXPECT_EQ(status.threads, 2);
  EXPECT_EQ(status.capacity, 64);   // 32 x threads
  EXPECT_EQ(status.build_fingerprint, kBuildFingerprint);
  EXPECT_EQ(status.protocol_version, cgnp_WIRE_PROTOCOL_VERSION);
  EXPECT_EQ(status.in_hand, 0);

  // Tasks: three valid genomes, the wrong length, NaN, a value outside its allele set.
  const Genome own = Encode(*run.network);
  ASSERT_GE(own.size(), 2u);
  std::map<std::uint64_t, Genome> valid{{1, own},
                                        {2, OtherGenome(*run.network, 7, 1)},
                                        {3, OtherGenome(*run.network, 13, 5)}};
  Genome shorter = own;
  shorter.pop_back();
  Genome nan = own;
  nan[0] = std::numeric_limits<double>::quiet_NaN();
  Genome outside = own;
  outside[1] = 12345.678;
  dds::TaskBatchMsg batch{status.worker_id, run.msg.run_id, run.msg.content_hash, {}};
  for (const auto& [id, genome] : valid) batch.tasks.push_back(dds::TaskMsg{id, genome});
  batch.tasks.push_back(dds::TaskMsg{4, shorter});
  batch.tasks.push_back(dds::TaskMsg{5, nan});
  batch.tasks.push_back(dds::TaskMsg{6, outside});
  // A run nobody defined, a definition the worker does not know, and tasks for someone else.
  const dds::TaskBatchMsg unknown{status.worker_id, "no-such-run", 42, {dds::TaskMsg{10, own}}};
  const dds::TaskBatchMsg wrong_hash{status.worker_id, run.msg.run_id, run.msg.content_hash + 1,
                                     {dds::TaskMsg{11, own}}};
  const dds::TaskBatchMsg elsewhere{"someone-else", run.msg.run_id, run.msg.content_hash, {dds::TaskMsg{99, own}}};
  peer.Send(elsewhere);
  peer.Send(unknown);
  peer.Send(wrong_hash);
  peer.Send(batch);

  const std::set<std::uint64_t> answered{1, 2, 3, 4, 5, 6, 10, 11};
  auto all_in = [&](const std::set<std::uint64_t>& wanted) {
    return peer.WaitUntil([&] {
      std::set<std::uint64_t> got;
      for (const Received& r : peer.results()) got.insert(r.result.task_id);
      return std::includes(got.begin(), got.end(), wanted.begin(), wanted.end());
    });
  };
  ASSERT_TRUE(all_in(answered)) << peer.results().size() << " results";
  // One task more, sent once every answer is in: the worker writes every result through one
  // writer, whose samples arrive in order, so a duplicate or stray result written before the
  // last task's answer has arrived by the time that answer has.
  constexpr std::uint64_t kLast = 12;
  peer.Send(dds::TaskBatchMsg{status.worker_id, run.msg.run_id, run.msg.content_hash,
                              {dds::TaskMsg{kLast, OtherGenome(*run.network, 3, 2)}}});
  std::set<std::uint64_t> expected = answered;
  expected.insert(kLast);
  ASSERT_TRUE(all_in(expected)) << "no answer to the last task";
  const auto by_task = ByTask(peer.results());
  for (const auto& [id, results] : by_task) {
    EXPECT_TRUE(expected.count(id)) << "a result for task " << id;
    EXPECT_EQ(results.size(), 1u) << "results for task " << id;
    for (const Received& r : results) EXPECT_EQ(r.worker_id, status.worker_id);
  }

  const pb::Scenario scenario = ResolveScenario(run.definition.scenario(), "test");
  for (const auto& [id, genome] : valid) {
    ASSERT_TRUE(by_task.count(id));
    const Received& r = by_task.at(id).front();
    EXPECT_EQ(r.run_id, run.msg.run_id);
    ASSERT_TRUE(r.result.ok) << "task " << id << ": " << r.result.error;
    const Evaluation local = Evaluate(Decode(*run.network, genome).get(), scenario, 1);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(r.result.fitness), std::bit_cast<std::uint64_t>(local.fitness))
        << "task " << id << ": " << r.result.fitness << " over DDS, " << local.fitness << " in process";
    const std::map<std::string, double> metrics(r.result.metrics.begin(), r.result.metrics.end());
    EXPECT_EQ(metrics, local.metrics) << "task " << id;
    EXPECT_GE(r.result.seconds, 0.0);
  }
  auto error_of = [&](std::uint64_t id) -> std::string {
    if (!by_task.count(id)) return "<no result>";
    const dds::ResultMsg& r = by_task.at(id).front().result;
    EXPECT_FALSE(r.ok) << "task " << id;
    return r.error;
  };
  EXPECT_TRUE(Contains(error_of(4), "genome has " + std::to_string(shorter.size()) + " genes")) << error_of(4);
  EXPECT_TRUE(Contains(error_of(5), "genome[0]") && Contains(error_of(5), "nan") &&
              Contains(error_of(5), "allele set"))
      << error_of(5);
  EXPECT_TRUE(Contains(error_of(6), "genome[1]") && Contains(error_of(6), "allele set")) << error_of(6);
  EXPECT_EQ(error_of(10), "unknown run no-such-run");
  EXPECT_EQ(error_of(11), "run definition " + Hex64(run.msg.content_hash + 1) + " not known");
  EXPECT_EQ(by_task.count(99), 0u) << "the worker took a task for someone else";

  // Its status catches up with the work done (at least every 2 s).
  EXPECT_TRUE(peer.WaitUntil([&] {
    const auto statuses = peer.StatusesOf(status.worker_id);
    return !statuses.empty() && statuses.back().tasks_done == expected.size() && statuses.back().in_hand == 0;
  }, 5s)) << "the status does not show " << expected.size() << " tasks done";

  // SIGTERM: exit 0, status disposed.
  worker_->Signal(SIGTERM);
  const std::optional<int> exit = worker_->WaitExit(10s);
  ASSERT_EQ(exit, 0) << DescribeExit(exit);
  EXPECT_TRUE(peer.WaitUntil([&] { return peer.Disposed(status.worker_id); }, 10s))
      << (peer.NotAlive(status.worker_id) ? "not alive, but not disposed" : "still alive");

  const std::string log = Log();
  EXPECT_TRUE(Contains(log, "DDS config: " + kLoopback)) << log;
  EXPECT_TRUE(Contains(log, status.worker_id)) << log;
  EXPECT_TRUE(Contains(log, "learned run serve-test")) << log;
}

TEST_F(WorkerServiceTest, CrashAfterDiesOnTheFirstTask) {
  Peer peer(kCrashDomain);
  StartWorker(kCrashDomain, {"--threads", "2", "--test-crash-after", "1"});
  const TestRun run = MakeRun("crash-test");
  peer.Publish(run.msg);
  const dds::WorkerStatusMsg status = WaitForWorker(peer);
  ASSERT_FALSE(status.worker_id.empty());
  EXPECT_FALSE(worker_->WaitExit(0s)) << "died before any task";

  const Genome own = Encode(*run.network);
  peer.Send(dds::TaskBatchMsg{status.worker_id, run.msg.run_id, run.msg.content_hash,
                              {dds::TaskMsg{1, own}, dds::TaskMsg{2, own}}});
  const std::optional<int> exit = worker_->WaitExit(10s);
  ASSERT_EQ(exit, 128 + SIGKILL) << DescribeExit(exit);
  // Once its status is no longer alive (its lease ran out), nothing it sent is still on the
  // way: a result written before it died would have come first.
  ASSERT_TRUE(peer.WaitUntil([&] { return peer.NotAlive(status.worker_id); }, 10s)) << "still alive";
  EXPECT_TRUE(peer.results().empty()) << "it evaluated before dying";
}

TEST_F(WorkerServiceTest, TestSwitchesNoopWrongFitnessAndHang) {
  Peer peer(kSwitchesDomain);
  StartWorker(kSwitchesDomain, {"--threads", "2", "--test-noop-evaluation", "--test-wrong-fitness",
                                "--test-hang-after", "1", "--worker-id", "switches-worker"});
  const TestRun run = MakeRun("switches-test");
  peer.Publish(run.msg);
  const dds::WorkerStatusMsg status = WaitForWorker(peer);
  ASSERT_EQ(status.worker_id, "switches-worker");

  // Task 1 is taken first and hangs; task 2: no simulation, sum of the genome + 1.
  peer.Send(dds::TaskBatchMsg{status.worker_id, run.msg.run_id, run.msg.content_hash,
                              {dds::TaskMsg{1, {1, 2, 3}}, dds::TaskMsg{2, {0.5, 0.25}}}});
  ASSERT_TRUE(peer.WaitUntil([&] { return !peer.results().empty(); })) << "no result";
  ASSERT_TRUE(peer.WaitUntil([&] {
    const auto statuses = peer.StatusesOf(status.worker_id);
    return !statuses.empty() && statuses.back().in_hand == 1 && statuses.back().tasks_done == 1;
  }, 5s)) << "the status does not show the hung task in hand";
  ASSERT_EQ(peer.results().size(), 1u);
  const dds::ResultMsg& r = peer.results().front().result;
  EXPECT_EQ(r.task_id, 2u);
  EXPECT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.fitness, 1.75);

  // A hung evaluation does not keep it from stopping.
  worker_->Signal(SIGTERM);
  const std::optional<int> exit = worker_->WaitExit(10s);
  ASSERT_EQ(exit, 0) << DescribeExit(exit);
  EXPECT_TRUE(peer.WaitUntil([&] { return peer.Disposed(status.worker_id); }, 10s));
  EXPECT_EQ(peer.results().size(), 1u);
}

}  // namespace
}  // namespace cgnp
