// The trainer (coordinator/trainer.h) when a worker turns out to have lied: its results are
// evaluated again and, if any was wrong, the run replays and ends exactly as a run the liar
// never took part in. The evaluations are real (in-process, the smoke scenario); only who
// computed each result, and when the liar is caught, are scripted here, standing in for
// the ResultVerifier over DDS (tested with real workers in tests/integration).
#include "trainer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cgnp/effective_genome.h"
#include "cgnp/network_io.h"
#include "in_process_evaluator.h"
#include "run_outputs/generations_csv.h"
#include "scenarios/evaluation.h"
#include "training_config.h"
#include "command_runner.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

using testing::Source;
using testing::TempDir;

std::string In(const TempDir& dir, const std::string& name) { return (dir.path() / name).string(); }

// Odd task ids go to "liar" until it is caught after `caught_after` calls; a lying liar adds
// 1 to every fitness it reports.
class ScriptedWorkers : public Evaluator {
 public:
  ScriptedWorkers(const pb::RunDefinition& definition, int caught_after, bool lies)
      : inner_(definition, 2, 3, nullptr), caught_after_(caught_after), lies_(lies) {}

  std::vector<TaskResult> EvaluateAll(const std::vector<EvaluationTask>& tasks) override {
    std::vector<TaskResult> results = inner_.EvaluateAll(tasks);
    for (size_t i = 0; i < tasks.size(); ++i) {
      const bool by_liar = !caught_ && tasks[i].task_id % 2 == 1 && !tasks[i].avoid.count("liar");
      results[i].worker = by_liar ? "liar" : "honest";
      if (by_liar && lies_) results[i].fitness += 1;
    }
    if (++calls_ == caught_after_) caught_ = true;
    return results;
  }
  std::vector<std::string> quarantined() const override {
    return caught_ ? std::vector<std::string>{"liar"} : std::vector<std::string>{};
  }

 private:
  InProcessEvaluator inner_;
  int caught_after_;
  bool lies_;
  int calls_ = 0;
  bool caught_ = false;
};

// Evaluates honestly until its `interrupt_at`-th call, which throws Interrupted as Ctrl-C
// does: the checkpoint of the last finished generation stands.
class InterruptingEvaluator : public Evaluator {
 public:
  InterruptingEvaluator(const pb::RunDefinition& definition, int interrupt_at)
      : inner_(definition, 2, 3, nullptr), interrupt_at_(interrupt_at) {}

  std::vector<TaskResult> EvaluateAll(const std::vector<EvaluationTask>& tasks) override {
    if (++calls_ == interrupt_at_) throw Interrupted();
    return inner_.EvaluateAll(tasks);
  }

 private:
  InProcessEvaluator inner_;
  int interrupt_at_;
  int calls_ = 0;
};

struct Outputs {
  std::string best, generations;
  nlohmann::json summary;
};

Outputs Train(const TempDir& dir, const std::string& name, Evaluator* evaluator, bool resume = false) {
  const TrainingPlan plan = LoadTrainingPlan(In(dir, "smoke.textproto"), "", std::nullopt);
  InProcessEvaluator honest(plan.definition, 2, 3, nullptr);
  const std::string out = In(dir, name);
  std::filesystem::create_directories(out);
  Trainer(plan, evaluator ? *evaluator : honest, out, nullptr).Run(resume);
  Outputs o{ReadFile(out + "/best.textproto"), "", nlohmann::json::parse(ReadFile(out + "/summary.json"))};
  std::ifstream csv(out + "/generations.csv");
  for (std::string line; std::getline(csv, line);) o.generations += line.substr(0, line.rfind(',')) + "\n";
  return o;
}

class TrainerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(In(dir_, "smoke.textproto"))
        << "name: \"smoke\"\n"
        << "network: \"" << Source("configs/networks/goal_defending.textproto") << "\"\n"
        << "scenario: \"" << Source("configs/scenarios/smoke_goal_defending.textproto") << "\"\n"
        << "seed: 5 evaluation_seed: 7\n"
        << "ga { population: 12 generations: 4 }\n"
        << "hill_climbing { top_fraction: 0.1 max_rounds: 2 }\n";
    clean_ = Train(dir_, "clean", nullptr);
  }
  pb::RunDefinition Definition() const { return LoadTrainingPlan(In(dir_, "smoke.textproto"), "", std::nullopt).definition; }

  void ExpectLikeTheCleanRun(const Outputs& o) const { ExpectSame(o, clean_); }
  static void ExpectSame(const Outputs& o, const Outputs& expected) {
    EXPECT_EQ(o.best, expected.best);
    EXPECT_EQ(o.generations, expected.generations);
    for (const char* key : {"best_fitness", "ga_best_fitness", "hc_best_fitness", "evaluations", "hc_rounds", "best_metrics",
                            "evaluations_by_phase", "hc_evaluations_by_climber", "hc_climbers"})
      EXPECT_EQ(o.summary[key], expected.summary[key]) << key;
  }
  // Writes the config again with `ga { ... optimizer: name }`.
  void ChooseOptimizer(const std::string& name) {
    std::string config = ReadFile(In(dir_, "smoke.textproto"));
    const std::string ga = "ga { population: 12 generations: 4";
    config.replace(config.find(ga), ga.size(), ga + " optimizer: \"" + name + "\"");
    std::ofstream(In(dir_, "smoke.textproto")) << config;
  }

  TempDir dir_;
  Outputs clean_;
};

// scenario_overrides: how a stage trains, under every preset; a preset's own scenario
// settings come after it.
TEST_F(TrainerTest, ScenarioOverridesHoldUnderEveryPresetAndAPresetsOwnComeAfter) {
  std::ofstream(In(dir_, "smoke.textproto"), std::ios::app)
      << "scenario_overrides { goal_defending { shots: 7 } }\n"
      << "presets { name: \"plain\" }\n"
      << "presets { name: \"own\" scenario { goal_defending { shots: 9 } } }\n";
  const auto shots = [&](const std::string& preset) {
    return LoadTrainingPlan(In(dir_, "smoke.textproto"), preset, std::nullopt).definition.scenario().goal_defending().shots();
  };
  EXPECT_EQ(shots(""), 7);
  EXPECT_EQ(shots("plain"), 7);
  EXPECT_EQ(shots("own"), 9);
  EXPECT_FALSE(LoadTrainingPlan(In(dir_, "smoke.textproto"), "own", std::nullopt).config.has_scenario_overrides());
}

TEST_F(TrainerTest, WrongResultsFoundLateAreReplayedAway) {
  ScriptedWorkers workers(Definition(), /*caught_after=*/3, /*lies=*/true);
  const Outputs o = Train(dir_, "lied_to", &workers);
  ExpectLikeTheCleanRun(o);
  EXPECT_EQ(o.summary["dispatch"]["replays"], 1);
}

TEST_F(TrainerTest, RightResultsOfAQuarantinedWorkerNeedNoReplay) {
  ScriptedWorkers workers(Definition(), /*caught_after=*/3, /*lies=*/false);
  const Outputs o = Train(dir_, "not_lied_to", &workers);
  ExpectLikeTheCleanRun(o);
  EXPECT_EQ(o.summary["dispatch"]["replays"], 0);
}

TEST_F(TrainerTest, WithoutTheReplayTheLiesWouldShow) {
  // The liar is never caught: the run differs, so the two tests above can fail.
  ScriptedWorkers workers(Definition(), /*caught_after=*/-1, /*lies=*/true);
  const Outputs o = Train(dir_, "fooled", &workers);
  EXPECT_NE(o.generations, clean_.generations);
}

TEST_F(TrainerTest, ASeededGaStartsFromTheTemplateAndSaysWhatItWasWorth) {
  EXPECT_FALSE(clean_.summary.contains("template_fitness"));   // unseeded
  std::string config = ReadFile(In(dir_, "smoke.textproto"));
  const std::string ga = "ga { population: 12 generations: 4";
  config.replace(config.find(ga), ga.size(), ga + " seed_with_template: true");
  std::ofstream(In(dir_, "smoke.textproto")) << config;
  const Outputs seeded = Train(dir_, "seeded", nullptr);
  ASSERT_TRUE(seeded.summary.contains("template_fitness"));
  const double template_fitness = seeded.summary["template_fitness"];
  EXPECT_GE(seeded.summary["ga_best_fitness"].get<double>(), template_fitness);   // elitism keeps it
  EXPECT_NE(seeded.generations, clean_.generations);   // the first individual differs
}

// Records every genome it is asked to evaluate.
class RecordingEvaluator : public Evaluator {
 public:
  explicit RecordingEvaluator(const pb::RunDefinition& definition) : inner_(definition, 2, 3, nullptr) {}
  std::vector<TaskResult> EvaluateAll(const std::vector<EvaluationTask>& tasks) override {
    for (const EvaluationTask& t : tasks) genomes.push_back(t.genome);
    return inner_.EvaluateAll(tasks);
  }
  std::vector<Genome> genomes;

 private:
  InProcessEvaluator inner_;
};

// Results are kept by effective genome: with a node that never runs (no connection leads to
// it) but has optimised genes, every task is an effective genome, none is asked twice, and
// the best genome with that node's genes changed costs nothing more.
TEST_F(TrainerTest, GenomesThatDifferOnlyInNodesThatNeverRunShareOneResult) {
  std::ofstream(In(dir_, "idle_node.textproto"))
      << ReadFile(Source("configs/networks/goal_defending.textproto"))
      << "nodes { connections: 0 set_wheels { speed_left: 0.5 speed_right: 0.25 } }\n";
  std::string config = ReadFile(In(dir_, "smoke.textproto"));
  const std::string network = Source("configs/networks/goal_defending.textproto");
  config.replace(config.find(network), network.size(), In(dir_, "idle_node.textproto"));
  std::ofstream(In(dir_, "smoke.textproto")) << config;
  const TrainingPlan plan = LoadTrainingPlan(In(dir_, "smoke.textproto"), "", std::nullopt);
  RecordingEvaluator recording(plan.definition);
  const Outputs o = Train(dir_, "idle", &recording);
  const auto templ = BuildNetwork(plan.definition.network(), BuildContext{"test", "", "", 0});
  const EffectiveGenome effective(*templ);
  const std::set<Genome> distinct(recording.genomes.begin(), recording.genomes.end());
  EXPECT_EQ(distinct.size(), recording.genomes.size());
  EXPECT_EQ(o.summary["evaluations"].get<size_t>(), recording.genomes.size());
  for (const Genome& g : recording.genomes) EXPECT_EQ(effective.Of(g), g);
  Genome best = Encode(*LoadNetwork(In(dir_, "idle/best.textproto")));
  const size_t idle_gene = best.size() - 2;   // the idle node's speed_left
  EXPECT_NE(best[idle_gene], -1);
  best[idle_gene] = -1;
  EXPECT_TRUE(distinct.count(effective.Of(best)));
}

// Every optimizer resumes bit-identical: interrupted while evaluating generation 2 (the
// third evaluation call; the checkpoint holds generation 1), resumed, it ends as the run
// never interrupted. An optimizer whose state is not all in the population and the
// checkpointed random stream (SaveState) fails this.
class OptimizerResumeTest : public TrainerTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(OptimizerResumeTest, AnInterruptedRunResumesToTheUninterruptedOutputs) {
  const std::string optimizer = GetParam();
  ChooseOptimizer(optimizer);
  const Outputs uninterrupted = Train(dir_, "uninterrupted", nullptr);
  if (optimizer != "simple_ga") {
    EXPECT_NE(uninterrupted.generations, clean_.generations);   // the config chose it
  }

  InterruptingEvaluator interrupting(Definition(), /*interrupt_at=*/3);
  EXPECT_THROW(Train(dir_, "resumed", &interrupting), Interrupted);
  pb::Checkpoint checkpoint;
  ASSERT_TRUE(checkpoint.ParseFromString(ReadFile(In(dir_, "resumed") + "/checkpoint.pb")));
  EXPECT_EQ(checkpoint.csv_rows_size(), 2);   // generations 0 and 1
  ExpectSame(Train(dir_, "resumed", nullptr, /*resume=*/true), uninterrupted);
}

// gen0_best.textproto is written with generation 0's checkpoint (a checkpoint implies it),
// ga_best.textproto when the GA ends; an interrupted and resumed run writes the clean run's.
// hill_climbing.confirmation: the one climber (the top 5% of 12) moves only to a neighbour
// that is better on the confirmation seeds' shots too, so the best network beats the GA's
// best there; the confirmation's evaluations are counted apart; and a run interrupted in hill
// climbing resumes to the uninterrupted outputs (the figures are in the checkpoint).
TEST_F(TrainerTest, ConfirmedClimbingMovesOnlyWhereTheConfirmationShotsAgreeAndResumesAlike) {
  std::string config = ReadFile(In(dir_, "smoke.textproto"));
  const std::string hc = "hill_climbing { top_fraction: 0.1 max_rounds: 2 }";
  config.replace(config.find(hc), hc.size(),
                 "hill_climbing { top_fraction: 0.05 max_rounds: 3 confirmation { seeds: [101, 102] } }");
  std::ofstream(In(dir_, "smoke.textproto")) << config;
  const Outputs confirmed = Train(dir_, "confirmed", nullptr);
  const std::uint64_t confirmations = confirmed.summary["evaluations_by_phase"]["hc_confirmation"];
  EXPECT_GE(confirmations, 4u) << "the climber and a neighbour at least, on 2 seeds each";
  EXPECT_EQ(confirmations % 2, 0u);
  ASSERT_EQ(confirmed.summary["hc_climbers"].size(), 1u);
  ASSERT_TRUE(confirmed.summary["hc_climbers"][0]["improved"].get<bool>()) << "a move to check";

  const pb::RunDefinition definition = Definition();
  auto on_confirmation_shots = [&](const std::string& file) {
    const auto network = LoadNetwork(In(dir_, "confirmed") + "/" + file);
    return Evaluate(network.get(), definition.scenario(), 101).fitness +
           Evaluate(network.get(), definition.scenario(), 102).fitness;
  };
  EXPECT_GT(on_confirmation_shots("best.textproto"), on_confirmation_shots("ga_best.textproto"));

  InterruptingEvaluator interrupting(definition, /*interrupt_at=*/7);   // 5 GA calls, then round 2
  EXPECT_THROW(Train(dir_, "resumed", &interrupting), Interrupted);
  ExpectSame(Train(dir_, "resumed", nullptr, /*resume=*/true), confirmed);
}

// issue 15, "Where evaluations go": the GA's and hill climbing's shares, and each climber's.
TEST_F(TrainerTest, TheSummaryCountsEvaluationsPerPhaseAndPerClimber) {
  const nlohmann::json& s = clean_.summary;
  const std::uint64_t ga = s["evaluations_by_phase"]["ga"], hc = s["evaluations_by_phase"]["hill_climbing"];
  EXPECT_EQ(ga + hc, s["evaluations"].get<std::uint64_t>());
  // The GA's share is the count on generation 4's row of generations.csv (cumulative).
  std::istringstream rows(clean_.generations);
  std::string line;
  for (int i = 0; i <= 5; ++i) std::getline(rows, line);   // the header, then generations 0..4
  EXPECT_EQ(line.substr(line.rfind(',') + 1), std::to_string(ga)) << line;
  const std::vector<std::uint64_t> climbers = s["hc_evaluations_by_climber"];
  ASSERT_EQ(climbers.size(), 2u) << "the top 10% of 12, rounded up";
  std::uint64_t sum = 0;
  for (std::uint64_t n : climbers) {
    EXPECT_GT(n, 0u);
    sum += n;
  }
  EXPECT_EQ(sum, hc);
  EXPECT_GT(hc, 0u);
}

// Each climber's account agrees with the run: it started as the c-th best distinct genome of
// the final GA population (the best at generation 4's row maximum), its evaluations are
// hc_evaluations_by_climber's, it improved exactly when it moved, and the best at the end is
// the hill-climbing best.
TEST_F(TrainerTest, EachClimbersAccountMatchesTheRun) {
  const nlohmann::json& s = clean_.summary;
  const nlohmann::json& climbers = s["hc_climbers"];
  ASSERT_EQ(climbers.size(), 2u);
  const std::vector<GenerationRow> rows = ReadGenerations(In(dir_, "clean") + "/generations.csv");
  EXPECT_EQ(climbers[0]["start_fitness"].get<double>(), rows[4].max);
  EXPECT_GE(climbers[0]["start_fitness"].get<double>(), climbers[1]["start_fitness"].get<double>());
  std::vector<int> end_ranks;
  for (size_t c = 0; c < climbers.size(); ++c) {
    const nlohmann::json& a = climbers[c];
    EXPECT_EQ(a["start_rank"], c + 1);
    EXPECT_EQ(a["evaluations"], s["hc_evaluations_by_climber"][c]);
    EXPECT_GE(a["end_fitness"].get<double>(), a["start_fitness"].get<double>());
    EXPECT_LE(a["rounds_moved"].get<int>(), s["hc_rounds"].get<int>());
    EXPECT_EQ(a["improved"].get<bool>(), a["rounds_moved"].get<int>() > 0) << c;
    EXPECT_EQ(a["improved"].get<bool>(), a["end_fitness"].get<double>() > a["start_fitness"].get<double>()) << c;
    if (a["end_rank"] == 1) {
      EXPECT_EQ(a["end_fitness"].get<double>(), s["hc_best_fitness"].get<double>());
    }
    end_ranks.push_back(a["end_rank"]);
  }
  std::sort(end_ranks.begin(), end_ranks.end());
  EXPECT_EQ(end_ranks, (std::vector<int>{1, 2}));
}

TEST_F(TrainerTest, TheBestOfGenerationZeroAndOfTheGaAreWrittenBesideBest) {
  const std::string clean = In(dir_, "clean");
  // Each is worth, in the training scenario, the maximum of its generations.csv row.
  const pb::RunDefinition definition = Definition();
  const std::vector<GenerationRow> rows = ReadGenerations(clean + "/generations.csv");
  const int g = 4;
  for (const auto& [name, row] : {std::pair{"gen0_best.textproto", 0}, std::pair{"ga_best.textproto", g}}) {
    const auto network = LoadNetwork(clean + "/" + name);
    EXPECT_DOUBLE_EQ(Evaluate(network.get(), definition.scenario(), definition.evaluation_seed()).fitness, rows[row].max)
        << name;
  }
  InterruptingEvaluator interrupting(Definition(), /*interrupt_at=*/2);   // generation 1's evaluation
  EXPECT_THROW(Train(dir_, "resumed", &interrupting), Interrupted);
  const std::string resumed = In(dir_, "resumed");
  ASSERT_TRUE(std::filesystem::exists(resumed + "/checkpoint.pb"));
  ASSERT_TRUE(std::filesystem::exists(resumed + "/gen0_best.textproto"));
  EXPECT_FALSE(std::filesystem::exists(resumed + "/ga_best.textproto"));   // the GA has not ended
  Train(dir_, "resumed", nullptr, /*resume=*/true);
  for (const char* name : {"gen0_best.textproto", "ga_best.textproto"})
    EXPECT_EQ(ReadFile(resumed + "/" + name), ReadFile(clean + "/" + name)) << name;
}

// Every row of the optimizer table, so that a new optimizer is tested without a line here.
std::vector<std::string> EveryOptimizer() {
  std::vector<std::string> names;
  for (const OptimizerType& type : OptimizerTypes()) names.push_back(type.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryOptimizer, OptimizerResumeTest, ::testing::ValuesIn(EveryOptimizer()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// A resumed run counts the time of the runs before it: the checkpoint's training_seconds,
// or (a checkpoint from before it had them) the seconds of the generations it holds.
TEST_F(TrainerTest, TrainingTimeCountsTheRunsAResumedRunContinues) {
  const std::string out = In(dir_, "clean");
  const std::string path = out + "/checkpoint.pb";
  pb::Checkpoint checkpoint;
  ASSERT_TRUE(checkpoint.ParseFromString(ReadFile(path)));
  EXPECT_GT(checkpoint.training_seconds(), 0);
  const TrainingPlan plan = LoadTrainingPlan(In(dir_, "smoke.textproto"), "", std::nullopt);
  InProcessEvaluator evaluator(plan.definition, 2, 3, nullptr);
  auto resumed_seconds = [&](const pb::Checkpoint& c) {
    WriteFileAtomically(path, c.SerializeAsString());
    Trainer(plan, evaluator, out, nullptr).Run(true);
    return nlohmann::json::parse(ReadFile(out + "/summary.json"))["wall_seconds"].get<double>();
  };

  checkpoint.set_training_seconds(1000);
  const double counted = resumed_seconds(checkpoint);
  EXPECT_GE(counted, 1000);
  EXPECT_LT(counted, 1060);

  checkpoint.clear_training_seconds();
  for (std::string& row : *checkpoint.mutable_csv_rows()) row = row.substr(0, row.rfind(',')) + ",250";
  const double from_rows = resumed_seconds(checkpoint);
  EXPECT_GE(from_rows, 250.0 * checkpoint.csv_rows_size());
  EXPECT_LT(from_rows, 250.0 * checkpoint.csv_rows_size() + 60);
}

}  // namespace
}  // namespace cgnp
