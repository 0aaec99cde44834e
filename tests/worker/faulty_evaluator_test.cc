// FaultyEvaluator (worker/service/faulty_evaluator.h): serve's --test-* faults, injected
// around the real evaluation. Dying and hanging are replaced by recorders.
#include "service/faulty_evaluator.h"

#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>

#include "scenarios/run_evaluator.h"
#include "test_run.h"

namespace cgnp {
namespace {

// What the inner evaluator was asked, and a fixed answer.
class Recorder : public TaskEvaluator {
 public:
  void Received(std::uint64_t received, std::uint64_t) override { last_received = received; }
  TaskResult Evaluate(const Task& task) const override {
    ++evaluated;
    TaskResult r;
    r.ok = true;
    r.fitness = 10;
    r.seconds = 0.25;
    r.metrics = {{"saves", static_cast<double>(task.task_id)}};
    return r;
  }
  std::uint64_t last_received = 0;
  mutable int evaluated = 0;
};

class FaultyEvaluatorTest : public testing::Test {
 protected:
  FaultyEvaluatorTest() : run_(Definition()) {}

  static pb::RunDefinition Definition() {
    pb::RunDefinition d;
    d.ParseFromString(testing_run::DefinitionMsg("r").definition);
    return d;
  }

  FaultyEvaluator Make(TestFaults faults) {
    return FaultyEvaluator(inner_, faults, log_, {[this] { ++deaths_; }, [this] { ++hangs_; }});
  }

  TaskResult Evaluate(const FaultyEvaluator& e, std::uint64_t taken, const Genome& genome = {1, 2, 0.5}) {
    return e.Evaluate({"r", 100 + taken, genome, run_, taken});
  }

  RunEvaluator run_;
  std::shared_ptr<Recorder> inner_ = std::make_shared<Recorder>();
  std::shared_ptr<spdlog::logger> log_ = std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::null_sink_mt>());
  int deaths_ = 0, hangs_ = 0;
};

TEST_F(FaultyEvaluatorTest, WithoutFaultsItIsTheInnerEvaluation) {
  FaultyEvaluator e = Make({});
  const TaskResult r = Evaluate(e, 1);
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.fitness, 10);
  EXPECT_EQ(r.metrics.at("saves"), 101);
  e.Received(5, 42);
  EXPECT_EQ(inner_->last_received, 5u) << "forwarded";
  EXPECT_EQ(deaths_ + hangs_, 0);
  EXPECT_FALSE(TestFaults{}.any());
}

TEST_F(FaultyEvaluatorTest, CrashAfterDiesAsTheNthTaskArrives) {
  FaultyEvaluator e = Make({.crash_after = 3});
  e.Received(1, 11);
  e.Received(2, 12);
  EXPECT_EQ(deaths_, 0);
  e.Received(3, 13);
  EXPECT_EQ(deaths_, 1);
  e.Received(4, 14);
  EXPECT_EQ(deaths_, 1) << "once";
}

TEST_F(FaultyEvaluatorTest, HangAfterHangsTheThreadThatTakesTheNthTask) {
  FaultyEvaluator e = Make({.hang_after = 2});
  Evaluate(e, 1);
  EXPECT_EQ(hangs_, 0);
  Evaluate(e, 2);
  EXPECT_EQ(hangs_, 1);
  Evaluate(e, 3);
  EXPECT_EQ(hangs_, 1);
}

TEST_F(FaultyEvaluatorTest, NoopEvaluationSumsTheGenomeWithoutTheInnerEvaluation) {
  FaultyEvaluator e = Make({.noop_evaluation = true});
  const TaskResult r = Evaluate(e, 1, {0.5, 0.25, 1});
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.fitness, 1.75);
  EXPECT_TRUE(r.metrics.empty());
  EXPECT_EQ(inner_->evaluated, 0);
  const TaskResult nan = Evaluate(e, 2, {std::nan("")});
  EXPECT_FALSE(nan.ok);
  EXPECT_EQ(nan.error, "the fitness is not a finite number");
}

TEST_F(FaultyEvaluatorTest, ANoopEvaluationWithASyntheticCostTakesThatLong) {
  const SyntheticCost cost{30, 0};
  FaultyEvaluator e = Make({.noop_evaluation = true, .cost = cost});
  const TaskResult r = Evaluate(e, 3, {0.5, 0.25});
  EXPECT_EQ(r.fitness, 0.75);
  EXPECT_GE(r.seconds, SyntheticCostSeconds(3, cost)) << "it sleeps its cost before answering";
  EXPECT_EQ(inner_->evaluated, 0);
}

TEST_F(FaultyEvaluatorTest, WrongFitnessLiesByOneOnOkResults) {
  FaultyEvaluator e = Make({.noop_evaluation = true, .wrong_fitness = true});
  EXPECT_EQ(Evaluate(e, 1, {0.5, 0.25}).fitness, 1.75) << "as the worker service test expects";
  const TaskResult nan = Evaluate(e, 2, {std::nan("")});
  EXPECT_FALSE(nan.ok) << "an error stays an error";
}

TEST_F(FaultyEvaluatorTest, FailTasksTurnsEveryResultIntoAnErrorKeepingItsTime) {
  FaultyEvaluator e = Make({.fail_tasks = true});
  const TaskResult r = Evaluate(e, 1);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "--test-fail-tasks: this worker fails every task");
  EXPECT_EQ(r.seconds, 0.25);
}

TEST(RunTaskEvaluatorTest, EvaluatesWithTheRunsEvaluator) {
  pb::RunDefinition d;
  d.ParseFromString(testing_run::DefinitionMsg("r").definition);
  const RunEvaluator run(d);
  const Genome genome(run.genome_length() + 1, 0.0);   // the wrong length: an error, not a crash
  const TaskResult r = RunTaskEvaluator().Evaluate({"r", 1, genome, run, 1});
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.error.empty());
}

}  // namespace
}  // namespace cgnp
