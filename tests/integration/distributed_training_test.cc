// Coordinator and workers as real processes over real DDS on loopback (each test on its
// own domain, so tests run in parallel). Faults are triggered by events (a worker's N-th
// task, a worker holding tasks), never by sleeps; the assertions are on outcomes: the run
// ends, its outputs equal the in-process run's, the dispatch counted what happened.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "dds/dds_config.h"
#include "dds/messages.h"
#include "dds/topics.h"
#include "harness.h"

namespace cgnp::testing {
namespace {

using std::chrono::seconds;

class DistributedTrainingTest : public ::testing::Test {
 protected:
  // Each test its own domain: workers serve every run on their domain.
  int Domain() const { return TestDomain(); }
  TempDir dir_;
};

TEST_F(DistributedTrainingTest, LocalWorkersMatchTheInProcessRun) {
  const std::string config = WriteConfig(dir_, "smoke");
  const std::string out = dir_ / "dds";
  Process coordinator(TrainCommand(config, out, Domain(), {"--local-workers", "2"}), dir_ / "coordinator.log");
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(dir_ / "coordinator.log");
  ExpectSameOutputs(ReadOutputs(out), InProcess(config, dir_, "smoke"));
  EXPECT_EQ(Summary(out)["workers_seen"], 2);
}

TEST_F(DistributedTrainingTest, ThreeWorkersStartedByHand) {
  const std::string config = WriteConfig(dir_, "smoke");
  std::vector<Process> workers;
  for (int i = 0; i < 3; ++i) workers.emplace_back(WorkerCommand(Domain()), dir_ / ("worker" + std::to_string(i) + ".log"));
  const std::string out = dir_ / "dds";
  Process coordinator(TrainCommand(config, out, Domain()), dir_ / "coordinator.log");
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(dir_ / "coordinator.log");
  ExpectSameOutputs(ReadOutputs(out), InProcess(config, dir_, "smoke"));
  EXPECT_EQ(Summary(out)["workers_seen"], 3);
}

TEST_F(DistributedTrainingTest, AWorkerKilledMidGenerationLosesNoWork) {
  const std::string config = WriteConfig(dir_, "smoke");
  Process steady(WorkerCommand(Domain()), dir_ / "steady.log");
  Process doomed(WorkerCommand(Domain(), {"--test-crash-after", "20"}), dir_ / "doomed.log");   // SIGKILLs itself
  const std::string out = dir_ / "dds";
  Process coordinator(TrainCommand(config, out, Domain()), dir_ / "coordinator.log");
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(dir_ / "coordinator.log");
  EXPECT_FALSE(doomed.running());
  ExpectSameOutputs(ReadOutputs(out), InProcess(config, dir_, "smoke"));
  EXPECT_GE(Summary(out)["dispatch"]["reassignments"], 1);
}

TEST_F(DistributedTrainingTest, AHungEvaluationThreadIsCaughtByTheDeadline) {
  const std::string config = WriteConfig(dir_, "smoke");
  Process steady(WorkerCommand(Domain()), dir_ / "steady.log");
  Process stuck(WorkerCommand(Domain(), {"--test-hang-after", "10"}), dir_ / "stuck.log");
  const std::string out = dir_ / "dds";
  Process coordinator(TrainCommand(config, out, Domain()), dir_ / "coordinator.log");
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(dir_ / "coordinator.log");
  EXPECT_TRUE(stuck.running());   // alive on DDS the whole time: only the deadline saw it
  ExpectSameOutputs(ReadOutputs(out), InProcess(config, dir_, "smoke"));
  EXPECT_GE(Summary(out)["dispatch"]["reassignments"], 1);
  EXPECT_TRUE(FileContains(dir_ / "coordinator.log", "giving it to another worker"));
}

// A test-side DDS participant on the test's domain, to watch workers and runs.
class Observer {
 public:
  explicit Observer(int domain) {
    dds::SelectDdsConfig(LoopbackConfig());
    participant_ = dds::CreateParticipant(domain);
    status_topic_ = dds::CreateTopic(participant_.get(), dds::TopicKind::kWorkerStatus);
    status_reader_ = dds::CreateReader(participant_.get(), status_topic_.get(), dds::TopicKind::kWorkerStatus);
  }
  // The latest status of every worker seen.
  const std::map<std::string, dds::WorkerStatusMsg>& Workers() {
    for (const auto& s : dds::TakeWorkerStatus(status_reader_.get()))
      if (!s.build_fingerprint.empty() || !s.alive) {
        auto& w = workers_[s.worker_id];
        if (!s.build_fingerprint.empty()) w = s;
        w.alive = s.alive;
      }
    return workers_;
  }
  dds_entity_t participant() const { return participant_.get(); }

 private:
  dds::Entity participant_, status_topic_, status_reader_;
  std::map<std::string, dds::WorkerStatusMsg> workers_;
};

TEST_F(DistributedTrainingTest, AStoppedWorkersTasksGoToOthers) {
  const std::string config = WriteConfig(dir_, "smoke");
  Observer observer(Domain());
  Process steady(WorkerCommand(Domain(), {"--worker-id", "steady"}), dir_ / "steady.log");
  Process frozen(WorkerCommand(Domain(), {"--worker-id", "frozen"}), dir_ / "frozen.log");
  const std::string out = dir_ / "dds";
  Process coordinator(TrainCommand(config, out, Domain()), dir_ / "coordinator.log");
  // Stop it once it holds tasks: the event, not a time.
  ASSERT_TRUE(WaitFor([&] {
    const auto& w = observer.Workers();
    const auto it = w.find("frozen");
    return it != w.end() && it->second.in_hand > 0;
  }, seconds(60)));
  frozen.Signal(SIGSTOP);
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(dir_ / "coordinator.log");
  ExpectSameOutputs(ReadOutputs(out), InProcess(config, dir_, "smoke"));
  EXPECT_GE(Summary(out)["dispatch"]["reassignments"], 1);
  frozen.Signal(SIGCONT);
}

TEST_F(DistributedTrainingTest, AWorkerThatJoinsMidRunGetsWork) {
  const std::string config = WriteConfig(dir_, "smoke");
  Process first(WorkerCommand(Domain(), {"--worker-id", "first"}), dir_ / "first.log");
  const std::string out = dir_ / "dds";
  Process coordinator(TrainCommand(config, out, Domain()), dir_ / "coordinator.log");
  ASSERT_TRUE(WaitFor([&] { return GenerationsDone(out) >= 1; }, seconds(60)));
  Process late(WorkerCommand(Domain(), {"--worker-id", "late"}), dir_ / "late.log");
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(dir_ / "coordinator.log");
  ExpectSameOutputs(ReadOutputs(out), InProcess(config, dir_, "smoke"));
  EXPECT_EQ(Summary(out)["workers_seen"], 2);
}

TEST_F(DistributedTrainingTest, AKilledCoordinatorResumesBitIdentical) {
  const std::string config = WriteConfig(dir_, "smoke");
  Process worker_a(WorkerCommand(Domain()), dir_ / "a.log");
  Process worker_b(WorkerCommand(Domain()), dir_ / "b.log");
  const std::string out = dir_ / "dds";
  {
    Process coordinator(TrainCommand(config, out, Domain()), dir_ / "first.log");
    ASSERT_TRUE(WaitFor([&] { return GenerationsDone(out) >= 2; }, seconds(60)));
    coordinator.Signal(SIGKILL);
    coordinator.Wait(seconds(10));
  }
  // Without --resume the folder is refused.
  Process refused(TrainCommand(config, out, Domain()), dir_ / "refused.log");
  EXPECT_EQ(refused.Wait(seconds(30)), 2);
  Process resumed(TrainCommand(config, out, Domain(), {"--resume"}), dir_ / "resumed.log");
  ASSERT_EQ(resumed.Wait(seconds(120)), 0) << ReadText(dir_ / "resumed.log");
  ExpectSameOutputs(ReadOutputs(out), InProcess(config, dir_, "smoke"));
}

TEST_F(DistributedTrainingTest, SigintWritesACheckpointAndSaysHowToResume) {
  const std::string config = WriteConfig(dir_, "smoke");
  Process worker(WorkerCommand(Domain()), dir_ / "w.log");
  const std::string out = dir_ / "dds";
  Process coordinator(TrainCommand(config, out, Domain()), dir_ / "first.log");
  ASSERT_TRUE(WaitFor([&] { return GenerationsDone(out) >= 1; }, seconds(60)));
  coordinator.Signal(SIGINT);
  EXPECT_EQ(coordinator.Wait(seconds(30)), 130);
  EXPECT_TRUE(FileContains(dir_ / "first.log", "--resume"));
  Process resumed(TrainCommand(config, out, Domain(), {"--resume"}), dir_ / "resumed.log");
  ASSERT_EQ(resumed.Wait(seconds(120)), 0) << ReadText(dir_ / "resumed.log");
  ExpectSameOutputs(ReadOutputs(out), InProcess(config, dir_, "smoke"));
}

TEST_F(DistributedTrainingTest, TwoRunsShareOneDomainAndItsWorkers) {
  const std::string a = WriteConfig(dir_, "run_a");
  const std::string b = WriteConfig(dir_, "run_b", 5);
  Process w1(WorkerCommand(Domain()), dir_ / "w1.log");
  Process w2(WorkerCommand(Domain()), dir_ / "w2.log");
  Process run_a(TrainCommand(a, dir_ / "a", Domain()), dir_ / "a.log");
  Process run_b(TrainCommand(b, dir_ / "b", Domain()), dir_ / "b.log");
  ASSERT_EQ(run_a.Wait(seconds(120)), 0) << ReadText(dir_ / "a.log");
  ASSERT_EQ(run_b.Wait(seconds(120)), 0) << ReadText(dir_ / "b.log");
  ExpectSameOutputs(ReadOutputs(dir_ / "a"), InProcess(a, dir_, "a"));
  ExpectSameOutputs(ReadOutputs(dir_ / "b"), InProcess(b, dir_, "b"));
  EXPECT_EQ(Summary(dir_ / "a")["workers_seen"], 2);   // both runs were served by both workers
  EXPECT_EQ(Summary(dir_ / "b")["workers_seen"], 2);
}

// --seeds N: N runs at once on the same two workers; each seed's outputs are that seed's
// run alone, and the folder's copies are the run with the best training fitness.
TEST_F(DistributedTrainingTest, SeedsTrainAtOnceOnSharedWorkersEachAsAlone) {
  const std::string config = WriteConfig(dir_, "smoke");
  const std::string out = dir_ / "seeds";
  Process coordinator(TrainCommand(config, out, Domain(), {"--seeds", "2", "--local-workers", "2"}),
                      dir_ / "coordinator.log");
  ASSERT_EQ(coordinator.Wait(seconds(180)), 0) << ReadText(dir_ / "coordinator.log");
  const nlohmann::json seeds = nlohmann::json::parse(ReadText(out + "/seeds.json"));
  ASSERT_EQ(seeds["seeds"].size(), 2u);
  double best = -1;
  int chosen = 0;
  for (int seed : {1, 2}) {
    const std::string run = out + "/seed_" + std::to_string(seed);
    ExpectSameOutputs(ReadOutputs(run), InProcess(config, dir_, "seed" + std::to_string(seed),
                                                  {"--seed", std::to_string(seed)}));
    EXPECT_EQ(Summary(run)["workers_seen"], 2);   // both runs were served by both workers
    const double fitness = Summary(run)["best_fitness"];
    if (fitness > best) best = fitness, chosen = seed;
  }
  EXPECT_EQ(seeds["chosen_seed"], chosen);
  ExpectSameOutputs(ReadOutputs(out), ReadOutputs(out + "/seed_" + std::to_string(chosen)));
}

// An interrupted --seeds run saves every seed's checkpoint; --resume finishes each as alone.
TEST_F(DistributedTrainingTest, InterruptedSeedsResumeAsAlone) {
  const std::string config = WriteConfig(dir_, "smoke", 1, "reassign_bound_s: 1 no_worker_timeout_s: 60", 12);
  Process worker(WorkerCommand(Domain()), dir_ / "w.log");
  const std::string out = dir_ / "seeds";
  Process first(TrainCommand(config, out, Domain(), {"--seeds", "2"}), dir_ / "first.log");
  ASSERT_TRUE(WaitFor([&] { return GenerationsDone(out + "/seed_1") >= 1 && GenerationsDone(out + "/seed_2") >= 1; },
                      seconds(60)));
  first.Signal(SIGINT);
  EXPECT_EQ(first.Wait(seconds(30)), 130);
  EXPECT_TRUE(FileContains(dir_ / "first.log", "--seeds 2"));
  Process resumed(TrainCommand(config, out, Domain(), {"--seeds", "2", "--resume"}), dir_ / "resumed.log");
  ASSERT_EQ(resumed.Wait(seconds(120)), 0) << ReadText(dir_ / "resumed.log");
  for (int seed : {1, 2})
    ExpectSameOutputs(ReadOutputs(out + "/seed_" + std::to_string(seed)),
                      InProcess(config, dir_, "seed" + std::to_string(seed), {"--seed", std::to_string(seed)}));
}

TEST_F(DistributedTrainingTest, WithNoWorkerTheCoordinatorGivesUpWithStatus3) {
  const std::string config = WriteConfig(dir_, "lonely", 1, "no_worker_timeout_s: 2");
  Process coordinator(TrainCommand(config, dir_ / "out", Domain()), dir_ / "coordinator.log");
  EXPECT_EQ(coordinator.Wait(seconds(60)), 3);
  EXPECT_TRUE(FileContains(dir_ / "coordinator.log", "waiting for workers"));
  EXPECT_EQ(Summary(dir_ / "out")["status"], "failed");
}

TEST_F(DistributedTrainingTest, WorkersOfAnotherBuildAreIgnoredWithTheReason) {
  const std::string config = WriteConfig(dir_, "picky", 1, "no_worker_timeout_s: 3");
  Process stranger(WorkerCommand(Domain(), {"--test-fingerprint", "another build"}), dir_ / "stranger.log");
  Process coordinator(TrainCommand(config, dir_ / "out", Domain()), dir_ / "coordinator.log");
  EXPECT_EQ(coordinator.Wait(seconds(60)), 3);
  EXPECT_TRUE(FileContains(dir_ / "coordinator.log", "ignoring worker"));
  EXPECT_TRUE(FileContains(dir_ / "coordinator.log", "another build"));
}

TEST_F(DistributedTrainingTest, ATaskFailingThreeTimesStopsTheRunWithStatus3) {
  const std::string config = WriteConfig(dir_, "failing");
  Process broken(WorkerCommand(Domain(), {"--test-fail-tasks"}), dir_ / "broken.log");
  Process coordinator(TrainCommand(config, dir_ / "out", Domain()), dir_ / "coordinator.log");
  EXPECT_EQ(coordinator.Wait(seconds(60)), 3);
  EXPECT_TRUE(FileContains(dir_ / "coordinator.log", "failed 3 times"));
}

TEST_F(DistributedTrainingTest, NoWorkerHoldsMoreThanItsCapacity) {
  const std::string config = WriteConfig(dir_, "smoke");
  Observer observer(Domain());
  Process w1(WorkerCommand(Domain(), {"--worker-id", "w1"}), dir_ / "w1.log");
  Process w2(WorkerCommand(Domain(), {"--worker-id", "w2", "--threads", "2"}), dir_ / "w2.log");
  Process coordinator(TrainCommand(config, dir_ / "out", Domain()), dir_ / "coordinator.log");
  int over = 0, busy = 0;
  while (coordinator.running()) {
    for (const auto& [id, w] : observer.Workers()) {
      over += w.in_hand > w.capacity;
      busy += w.in_hand > 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(coordinator.Wait(seconds(5)), 0);
  EXPECT_GT(busy, 0);
  EXPECT_EQ(over, 0);
}

TEST_F(DistributedTrainingTest, ThirtyTwoWorkersAreAllUsedAndNothingIsCountedTwice) {
  constexpr int kWorkers = 32;
  const std::string config = WriteConfig(dir_, "many", 1, "reassign_bound_s: 5 no_worker_timeout_s: 60", 3, 96);
  Observer observer(Domain());
  std::vector<Process> workers;
  for (int i = 0; i < kWorkers; ++i) {
    const std::string id = "w" + std::to_string(100 + i).substr(1);
    workers.emplace_back(WorkerCommand(Domain(), {"--worker-id", id}), dir_ / (id + ".log"));
  }
  auto alive = [&] {
    int n = 0;
    for (const auto& [id, w] : observer.Workers()) n += w.alive;
    return n;
  };
  ASSERT_TRUE(WaitFor([&] { return alive() == kWorkers; }, seconds(60))) << alive() << " workers seen";
  const std::string out = dir_ / "dds";
  Process coordinator(TrainCommand(config, out, Domain()), dir_ / "coordinator.log");
  ASSERT_EQ(coordinator.Wait(seconds(180)), 0) << ReadText(dir_ / "coordinator.log");
  ExpectSameOutputs(ReadOutputs(out), InProcess(config, dir_, "many"));
  const nlohmann::json summary = Summary(out);
  EXPECT_EQ(summary["workers_seen"], kWorkers);
  EXPECT_EQ(summary["dispatch"]["duplicate_results"], 0);
  EXPECT_EQ(summary["dispatch"]["reassignments"], 0);
  const std::uint64_t sent = summary["dispatch"]["tasks_sent"];
  EXPECT_EQ(sent, summary["evaluations"].get<std::uint64_t>());
  // Every task was done exactly once, and by the workers' own count every worker did some.
  auto done = [&] {
    std::uint64_t sum = 0;
    for (const auto& [id, w] : observer.Workers()) sum += w.tasks_done;
    return sum;
  };
  EXPECT_TRUE(WaitFor([&] { return done() == sent; }, seconds(30))) << done() << " done, " << sent << " sent";
  for (const auto& [id, w] : observer.Workers()) EXPECT_GT(w.tasks_done, 0u) << id << " never got a task";
}

TEST_F(DistributedTrainingTest, ALyingWorkerIsCaughtAndTheRunEndsAsIfItHadNeverBeenThere) {
  const std::string config = WriteConfig(dir_, "verified");
  Process honest1(WorkerCommand(Domain(), {"--worker-id", "honest1"}), dir_ / "honest1.log");
  Process honest2(WorkerCommand(Domain(), {"--worker-id", "honest2"}), dir_ / "honest2.log");
  Process liar(WorkerCommand(Domain(), {"--worker-id", "liar", "--test-wrong-fitness"}), dir_ / "liar.log");
  const std::string out = dir_ / "dds", log = dir_ / "coordinator.log";
  Process coordinator(TrainCommand(config, out, Domain(), {"--verify-fraction", "0.25"}), log);
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(log);
  ExpectSameOutputs(ReadOutputs(out), InProcess(config, dir_, "verified"));
  const nlohmann::json dispatch = Summary(out)["dispatch"];
  EXPECT_EQ(dispatch["quarantined_workers"], 1);
  EXPECT_GE(dispatch["disagreements"], 1);
  EXPECT_GT(dispatch["verified_tasks"], 0);
  EXPECT_TRUE(FileContains(log, "worker liar quarantined"));
  EXPECT_FALSE(FileContains(log, "worker honest1 quarantined") || FileContains(log, "worker honest2 quarantined"));
}

// Shot slices (coordinator/shot_slicing.h): a small pursuit run (12 runs per evaluation,
// jittered starts) cut into 5 slices per evaluation on three worker processes, one of them
// lying about its slices' records, with half the slices verified: the outputs equal the
// unsliced in-process run's, and the liar is quarantined.
TEST_F(DistributedTrainingTest, ASlicedRunEqualsTheUnslicedOneAndItsLiarIsCaught) {
  const std::string config = dir_ / "pursuit.textproto";
  std::ofstream(config) << "name: \"sliced\"\n"
                        << "network: \"" << SourcePath("configs/networks/target_pursuit.textproto") << "\"\n"
                        << "scenario: \"" << SourcePath("configs/scenarios/target_pursuit.textproto") << "\"\n"
                        << "seed: 3 evaluation_seed: 7\n"
                        << "ga { population: 6 generations: 2 }\n"
                        << "hill_climbing { max_rounds: 1 }\n"
                        << "dispatch { reassign_bound_s: 1 no_worker_timeout_s: 60 }\n"
                        << "scenario_overrides { target_pursuit { columns: 3 rows: 2 headings: 2 ball_positions: 1 "
                           "time_limit_s: 2 } }\n";
  Process honest1(WorkerCommand(Domain(), {"--worker-id", "honest1"}), dir_ / "honest1.log");
  Process honest2(WorkerCommand(Domain(), {"--worker-id", "honest2"}), dir_ / "honest2.log");
  Process liar(WorkerCommand(Domain(), {"--worker-id", "liar", "--test-wrong-fitness"}), dir_ / "liar.log");
  const std::string out = dir_ / "dds", log = dir_ / "coordinator.log";
  Process coordinator(TrainCommand(config, out, Domain(), {"--shot-slices", "5", "--verify-fraction", "0.5"}), log);
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(log);
  ExpectSameOutputs(ReadOutputs(out), InProcess(config, dir_, "sliced"));
  const nlohmann::json dispatch = Summary(out)["dispatch"];
  EXPECT_EQ(dispatch["shot_slices"].get<std::uint64_t>(), 5 * dispatch["sliced_tasks"].get<std::uint64_t>());
  EXPECT_GT(dispatch["sliced_tasks"], 0);
  EXPECT_EQ(dispatch["quarantined_workers"], 1);
  EXPECT_TRUE(FileContains(log, "worker liar quarantined"));
}

// Goal Defending plays every shot in a world of its own, so it slices too: a 30-shot run cut
// into 7 slices per evaluation on two worker processes gives the unsliced in-process outputs.
TEST_F(DistributedTrainingTest, ASlicedGoalDefendingRunEqualsTheUnslicedOne) {
  const std::string config = dir_ / "defending.textproto";
  std::ofstream(config) << "name: \"sliced_defending\"\n"
                        << "network: \"" << SourcePath("configs/networks/goal_defending.textproto") << "\"\n"
                        << "scenario: \"" << SourcePath("configs/scenarios/smoke_goal_defending.textproto") << "\"\n"
                        << "seed: 5 evaluation_seed: 2\n"
                        << "ga { population: 6 generations: 2 }\n"
                        << "hill_climbing { max_rounds: 1 }\n"
                        << "dispatch { reassign_bound_s: 1 no_worker_timeout_s: 60 }\n";
  Process worker1(WorkerCommand(Domain(), {"--worker-id", "w1"}), dir_ / "w1.log");
  Process worker2(WorkerCommand(Domain(), {"--worker-id", "w2"}), dir_ / "w2.log");
  const std::string out = dir_ / "dds", log = dir_ / "coordinator.log";
  Process coordinator(TrainCommand(config, out, Domain(), {"--shot-slices", "7"}), log);
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(log);
  ExpectSameOutputs(ReadOutputs(out), InProcess(config, dir_, "sliced_defending"));
  const nlohmann::json dispatch = Summary(out)["dispatch"];
  EXPECT_GT(dispatch["sliced_tasks"], 0);
  EXPECT_EQ(dispatch["shot_slices"].get<std::uint64_t>(), 7 * dispatch["sliced_tasks"].get<std::uint64_t>());
}

TEST_F(DistributedTrainingTest, AVerifyFractionOutsideZeroToOneIsRefused) {
  Process coordinator(TrainCommand(WriteConfig(dir_, "bad"), dir_ / "out", Domain(), {"--verify-fraction", "1.5"}),
                      dir_ / "coordinator.log");
  EXPECT_EQ(coordinator.Wait(seconds(30)), 2);
  EXPECT_TRUE(FileContains(dir_ / "coordinator.log", "--verify-fraction"));
}

TEST_F(DistributedTrainingTest, AMonitorStartedLateSeesTheRun) {
  // Long enough (60 generations) that it is still running when the monitor looks.
  const std::string config = WriteConfig(dir_, "watched", 1, "reassign_bound_s: 1", 60);
  Process worker(WorkerCommand(Domain()), dir_ / "worker.log");
  Process coordinator(TrainCommand(config, dir_ / "out", Domain()), dir_ / "coordinator.log");
  ASSERT_TRUE(WaitFor([&] { return GenerationsDone(dir_ / "out") >= 1; }, seconds(60)));
  Process monitor({CoordinatorBinary(), "monitor", "--once", "--json", "--timeout", "20", "--domain",
                   std::to_string(Domain()), "--dds-config", LoopbackConfig()},
                  dir_ / "monitor.json");
  ASSERT_EQ(monitor.Wait(seconds(60)), 0) << ReadText(dir_ / "monitor.json");
  const nlohmann::json runs = nlohmann::json::parse(ReadText(dir_ / "monitor.json"));
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0]["name"], "watched");
  EXPECT_GE(runs[0]["generation"], 1);
  EXPECT_EQ(runs[0]["generations"], 60);
  EXPECT_EQ(coordinator.Wait(seconds(120)), 0);
}

}  // namespace
}  // namespace cgnp::testing
