// Shot slices (coordinator/shot_slicing.h): tasks cut into blocks of their runs, evaluated
// anywhere, reduced to the whole evaluation bit for bit; verification and quarantine on
// blocks; auto's rule. Real pursuit evaluations (the stage's tiny preset: 12 runs), no DDS.
#include "shot_slicing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "cgnp/network_io.h"
#include "in_process_evaluator.h"
#include "optimizer/allele_mutation.h"
#include "result_cache.h"
#include "result_verifier.h"
#include "scenarios/run_evaluator.h"
#include "training_config.h"
#include "util/random.h"

namespace cgnp {
namespace {

TrainingPlan TinyPursuit() {
  return LoadTrainingPlan(std::string(CGNP_SOURCE_DIR) + "/configs/stages/pursuit.textproto", "tiny", std::nullopt);
}

std::vector<EvaluationTask> RandomTasks(const TrainingPlan& plan, int n) {
  const auto network = BuildNetwork(plan.definition.network(), BuildContext{"test", "", "", 0});
  const std::vector<GeneInfo> genes = ListGenes(*network);
  Random random(11);
  std::vector<EvaluationTask> tasks;
  for (int i = 0; i < n; ++i) tasks.push_back({static_cast<std::uint64_t>(i + 1), RandomGenome(genes, random)});
  return tasks;
}

void ExpectSameBits(const TaskResult& a, const TaskResult& b, const std::string& what) {
  ASSERT_TRUE(a.ok && b.ok) << what << ": " << a.error << b.error;
  EXPECT_EQ(std::memcmp(&a.fitness, &b.fitness, sizeof(double)), 0) << what;
  ASSERT_EQ(a.metrics.size(), b.metrics.size()) << what;
  for (const auto& [name, value] : a.metrics) EXPECT_EQ(std::memcmp(&value, &b.metrics.at(name), sizeof(double)), 0) << what << " " << name;
}

TEST(ShotSlicingTest, EverySliceCountGivesTheWholeEvaluationsResultsBitForBit) {
  const TrainingPlan plan = TinyPursuit();
  const std::vector<EvaluationTask> tasks = RandomTasks(plan, 4);
  InProcessEvaluator whole(plan.definition, 2, 1, nullptr);
  const std::vector<TaskResult> expected = whole.EvaluateAll(tasks);
  for (int k : {1, 2, 3, 7, 12}) {
    InProcessEvaluator threads(plan.definition, 2, 1, nullptr);
    SlicingEvaluator sliced(threads, plan.definition.scenario(), k, [] { return 2; });
    const std::vector<TaskResult> got = sliced.EvaluateAll(tasks);
    ASSERT_EQ(got.size(), tasks.size());
    for (size_t i = 0; i < tasks.size(); ++i) ExpectSameBits(got[i], expected[i], "K " + std::to_string(k));
    const nlohmann::json counters = sliced.Counters();
    EXPECT_EQ(counters.value("shot_slices", 0), k > 1 ? 4 * k : 0) << "K 1 passes tasks through whole";
  }
}

// Workers that answer blocks in turn (skipping those a block must avoid and quarantined
// ones) with real evaluations; a liar adds 1 to every record.
class TakingTurns : public Evaluator {
 public:
  TakingTurns(const pb::RunDefinition& definition, std::vector<std::string> workers)
      : run_(definition), workers_(std::move(workers)) {}

  std::vector<TaskResult> EvaluateAll(const std::vector<EvaluationTask>& tasks) override {
    std::vector<TaskResult> out;
    for (const EvaluationTask& t : tasks) {
      ids.push_back(t.task_id);
      for (size_t k = 0;; ++k) {
        if (k == workers_.size()) throw RunFailure("no worker for task " + std::to_string(t.task_id));
        const std::string& w = workers_[next_++ % workers_.size()];
        if (t.avoid.count(w) || std::count(quarantined_.begin(), quarantined_.end(), w)) continue;
        TaskResult r = run_.Evaluate(t.genome, t.block);
        r.worker = w;
        if (liars.count(w))
          for (double& v : r.block_records) v += 1;
        if (short_answers.count(w)) r.block_records.pop_back();
        out.push_back(std::move(r));
        break;
      }
    }
    return out;
  }
  std::vector<std::string> quarantined() const override { return quarantined_; }
  void Quarantine(const std::string& w) override {
    if (!std::count(quarantined_.begin(), quarantined_.end(), w)) quarantined_.push_back(w);
  }

  std::set<std::string> liars, short_answers;
  std::vector<std::uint64_t> ids;

 private:
  RunEvaluator run_;
  std::vector<std::string> workers_;
  std::vector<std::string> quarantined_;
  size_t next_ = 0;
};

TEST(ShotSlicingTest, AReducedResultNamesEveryBlocksWorkerAndBlocksTravelUnderIdsOfTheirOwn) {
  const TrainingPlan plan = TinyPursuit();
  const std::vector<EvaluationTask> tasks = RandomTasks(plan, 2);
  TakingTurns workers(plan.definition, {"a", "b"});
  SlicingEvaluator sliced(workers, plan.definition.scenario(), 3, [] { return 2; });
  const std::vector<TaskResult> got = sliced.EvaluateAll(tasks);
  EXPECT_EQ(workers.ids, (std::vector<std::uint64_t>{BlockTaskId(1, 0), BlockTaskId(1, 1), BlockTaskId(1, 2),
                                                     BlockTaskId(2, 0), BlockTaskId(2, 1), BlockTaskId(2, 2)}));
  EXPECT_EQ(got[0].block_workers, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(got[0].worker, "a");
  ResultCache cache;
  cache.Put(tasks[0].genome, ResultCache::Entry::Of(got[0]));
  EXPECT_EQ(cache.From("b").size(), 1u) << "a worker quarantined later has the results it took part in redone";
  EXPECT_TRUE(cache.From("c").empty());
}

TEST(ShotSlicingTest, AWorkerLyingAboutASliceIsCaughtQuarantinedAndItsSlicesRedone) {
  const TrainingPlan plan = TinyPursuit();
  const std::vector<EvaluationTask> tasks = RandomTasks(plan, 3);
  InProcessEvaluator whole(plan.definition, 2, 1, nullptr);
  const std::vector<TaskResult> expected = whole.EvaluateAll(tasks);
  TakingTurns workers(plan.definition, {"a", "b", "c"});
  workers.liars = {"b"};
  ResultVerifier verifier(workers, 1.0);
  SlicingEvaluator sliced(verifier, plan.definition.scenario(), 4, [] { return 3; });
  const std::vector<TaskResult> got = sliced.EvaluateAll(tasks);
  EXPECT_EQ(workers.quarantined(), (std::vector<std::string>{"b"}));
  for (size_t i = 0; i < tasks.size(); ++i) {
    ExpectSameBits(got[i], expected[i], "task " + std::to_string(i));
    EXPECT_EQ(std::count(got[i].block_workers.begin(), got[i].block_workers.end(), "b"), 0);
  }
}

TEST(ShotSlicingTest, BlocksWhoseRecordsDoNotFitTogetherStopTheRun) {
  const TrainingPlan plan = TinyPursuit();
  TakingTurns workers(plan.definition, {"a"});
  workers.short_answers = {"a"};
  SlicingEvaluator sliced(workers, plan.definition.scenario(), 2, [] { return 1; });
  EXPECT_THROW(sliced.EvaluateAll(RandomTasks(plan, 1)), RunFailure);
}

TEST(ShotSlicingTest, AutoSlicesGivesEveryWorkerTwoBlocksOnlyWhenTasksAreFewerThanTwicePerWorker) {
  EXPECT_EQ(AutoSlices(2, 24, 480), 1) << "the quick population on two workers: whole";
  EXPECT_EQ(AutoSlices(100, 24, 480), 9) << "ceil(200 / 24)";
  EXPECT_EQ(AutoSlices(1000, 120, 480), 17);
  EXPECT_EQ(AutoSlices(10000, 1, 480), 256) << "at most kMaxSlices";
  EXPECT_EQ(AutoSlices(10000, 1, 12), 12) << "at most the runs";
  EXPECT_EQ(AutoSlices(0, 5, 12), 1) << "no worker yet: whole";
  EXPECT_EQ(AutoSlices(4, 0, 12), 1);
}

TEST(ShotSlicingTest, BlockIdsAreUniqueAndClearOfTheVerifiersCopyByte) {
  EXPECT_EQ(BlockTaskId(1, 0), 256u);
  EXPECT_EQ(BlockTaskId(1, 255), 511u);
  EXPECT_LT(BlockTaskId((std::uint64_t{1} << 48) - 1, 255), std::uint64_t{1} << 56);
  EXPECT_THROW(BlockTaskId(std::uint64_t{1} << 48, 0), RunFailure);
}

}  // namespace
}  // namespace cgnp
