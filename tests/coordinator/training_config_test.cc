// Defaults of a training config (coordinator/training_config.cc): each in one place, and a
// field whose 0 is a valid value (`optional` in training.proto) takes it only when unset.
#include "training_config.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "command_runner.h"
#include "util/input_error.h"

namespace cgnp {
namespace {

using testing::Source;
using testing::TempDir;

// The plan of a config whose `ga { ... }` holds `ga_fields`.
TrainingPlan PlanWithGa(const TempDir& dir, const std::string& ga_fields) {
  const std::string config = dir.File("c.textproto", "network: \"" + Source("configs/networks/goal_defending.textproto") +
                                                         "\"\nscenario: \"" +
                                                         Source("configs/scenarios/smoke_goal_defending.textproto") +
                                                         "\"\nga { population: 4 " + ga_fields + " }\n");
  return LoadTrainingPlan(config, "", std::nullopt);
}

TEST(TrainingConfigTest, UnsetGaFieldsTakeTheThesisSettings) {
  TempDir dir;
  const pb::GaSettings ga = PlanWithGa(dir, "").config.ga();
  EXPECT_EQ(ga.generations(), 40);
  EXPECT_EQ(ga.p_crossover(), 0.6);
  EXPECT_EQ(ga.p_mutation(), 0.08);
  EXPECT_TRUE(ga.elitism());
}

TEST(TrainingConfigTest, ZeroGenerationsAndProbabilitiesAreValues) {
  TempDir dir;
  const pb::GaSettings ga = PlanWithGa(dir, "generations: 0 p_crossover: 0 p_mutation: 0").config.ga();
  EXPECT_EQ(ga.generations(), 0);
  EXPECT_EQ(ga.p_crossover(), 0.0);
  EXPECT_EQ(ga.p_mutation(), 0.0);
}

TEST(TrainingConfigTest, GivingTheDefaultsOutrightHashesAsLeavingThemUnset) {
  // `optional` changes the bytes only of a field set to 0: a config giving the defaults
  // outright and one leaving them unset resolve to the same settings and the same hash.
  TempDir a, b;
  EXPECT_EQ(PlanWithGa(a, "generations: 40 p_crossover: 0.6 p_mutation: 0.08").config_hash,
            PlanWithGa(b, "").config_hash);
}

// LoadTrainingScenario reads what LoadTrainingPlan trains on, the template left unread: the
// same resolved scenario and evaluation seed for every stage and preset.
TEST(TrainingConfigTest, TheTrainingScenarioIsThePlansWithoutItsNetwork) {
  const char* before = std::getenv("CGNP_STAGES");
  const std::string stages_before = before ? before : "";
  ::setenv("CGNP_STAGES", Source("tests/data/golden").c_str(), 1);   // the keeper templates' stages
  for (const char* stage : {"pursuit", "rotation", "defending", "keeper", "keeper_thesis_conditions"})
    for (const char* preset : {"", "tiny", "quick"}) {
      const std::string config = Source(std::string("configs/stages/") + stage + ".textproto");
      const TrainingPlan plan = LoadTrainingPlan(config, preset, std::nullopt);
      const TrainingScenario trained = LoadTrainingScenario(config, preset);
      EXPECT_EQ(trained.scenario.SerializeAsString(), plan.definition.scenario().SerializeAsString())
          << stage << " " << preset;
      EXPECT_EQ(trained.evaluation_seed, plan.definition.evaluation_seed()) << stage << " " << preset;
    }
  ::unsetenv("CGNP_STAGES");
  EXPECT_NO_THROW(LoadTrainingScenario(Source("configs/stages/keeper.textproto"), "tiny")) << "without its stages";
  if (before) ::setenv("CGNP_STAGES", stages_before.c_str(), 1);
}

// An override can set a scenario field to 0 (scenario.proto's `optional` fields): the
// THESIS rule over a STRICT scenario, displacements and penalties off. Without presence, MergeFrom would keep the scenario's values silently.
TEST(TrainingConfigTest, ScenarioOverridesCanSetAFieldToZero) {
  TempDir dir;
  const std::string config = dir.File(
      "c.textproto", "network: \"" + Source("configs/networks/goal_defending.textproto") + "\"\nscenario: \"" +
                         Source("configs/scenarios/goal_keeper_strict.textproto") + "\"\n" +
                         "scenario_overrides { goal_keeper {\n"
                         "  shot { outcome_rule: THESIS } displacement_probability: 0 goal_entry_penalty: 0\n"
                         "  unrecovered_penalty: 0 } }\n");
  const pb::Scenario strict = LoadTrainingPlan(config, "", std::nullopt).definition.scenario();
  const pb::GoalKeeper& keeper = strict.goal_keeper();
  EXPECT_EQ(keeper.shot().outcome_rule(), pb::ShotDistribution::THESIS);
  EXPECT_EQ(keeper.displacement_probability(), 0);
  EXPECT_EQ(keeper.goal_entry_penalty(), 0);
  EXPECT_EQ(keeper.unrecovered_penalty(), 0);
}

// The message of the InputError loading `config` throws, or "" when it loads.
std::string RefusalOf(const std::string& config) {
  try {
    LoadTrainingPlan(config, "", std::nullopt);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// hill_climbing.confirmation: off without seeds; tries default 3; its seeds apart from the
// training's evaluation_seed; shots only for a scenario of shots.
TEST(TrainingConfigTest, ConfirmationSeedsAreApartFromTheTrainingsAndShotsNeedAScenarioOfShots) {
  TempDir dir;
  auto config = [&](const std::string& network, const std::string& scenario, const std::string& confirmation) {
    return dir.File("c.textproto", "network: \"" + Source("configs/networks/" + network + ".textproto") +
                                       "\"\nscenario: \"" + Source("configs/scenarios/" + scenario + ".textproto") +
                                       "\"\nevaluation_seed: 7\nga { population: 4 }\nhill_climbing { confirmation { " +
                                       confirmation + " } }\n");
  };
  const std::string defending = config("goal_defending", "smoke_goal_defending", "seeds: [11, 12]");
  const pb::HillClimbing hc = LoadTrainingPlan(defending, "", std::nullopt).config.hill_climbing();
  ASSERT_TRUE(hc.has_confirmation());
  EXPECT_EQ(hc.confirmation().tries(), 3);
  EXPECT_FALSE(LoadTrainingPlan(config("goal_defending", "smoke_goal_defending", "tries: 5"), "", std::nullopt)
                   .config.hill_climbing()
                   .has_confirmation())
      << "no seeds: off";
  std::string message = RefusalOf(config("goal_defending", "smoke_goal_defending", "seeds: [11, 7]"));
  EXPECT_NE(message.find("c.textproto: hill_climbing.confirmation.seeds: must not hold the training's evaluation_seed (7)"),
            std::string::npos)
      << message;
  message = RefusalOf(config("goal_defending", "smoke_goal_defending", "seeds: [11] tries: 0 shots: -1"));
  EXPECT_NE(message.find("hill_climbing.confirmation.shots"), std::string::npos) << message;
  message = RefusalOf(config("target_rotation", "target_rotation", "seeds: [11] shots: 100"));
  EXPECT_NE(message.find("hill_climbing.confirmation.shots: only for a scenario of shots"), std::string::npos) << message;
  EXPECT_EQ(RefusalOf(config("target_rotation", "target_rotation", "seeds: [11]")), "");
}

// dispatch.shot_slices (shot_slicing.h): K or auto for target pursuit and goal defending; the
// keeper and rotation refuse it naming the file, the setting and why.
TEST(TrainingConfigTest, ShotSlicesAreForScenariosWithIndependentRunsOnly) {
  TempDir dir;
  // A config of scenario `stage` (its file in configs/scenarios/) with `dispatch { ... }`.
  auto config = [&](const std::string& stage, const std::string& dispatch) {
    const std::string network = stage == "pursuit" ? "target_pursuit" : "goal_defending";
    const std::string scenario = stage == "pursuit" ? "target_pursuit" : stage == "keeper" ? "goal_keeper"
                                 : stage == "rotation" ? "target_rotation" : "goal_defending";
    return dir.File(stage + ".textproto", "network: \"" + Source("configs/networks/" + network + ".textproto") +
                                             "\"\nscenario: \"" + Source("configs/scenarios/" + scenario + ".textproto") +
                                             "\"\nga { population: 4 }\ndispatch { " + dispatch + " }\n");
  };
  EXPECT_EQ(ShotSlices(LoadTrainingPlan(config("pursuit", "shot_slices: 7"), "", std::nullopt).config.dispatch()), 7);
  EXPECT_EQ(ShotSlices(LoadTrainingPlan(config("pursuit", "shot_slices_auto: true"), "", std::nullopt).config.dispatch()), 0);
  EXPECT_EQ(ShotSlices(LoadTrainingPlan(config("pursuit", "batch_size: 16"), "", std::nullopt).config.dispatch()), 1);
  EXPECT_NE(RefusalOf(config("pursuit", "shot_slices: 0")).find("dispatch.shot_slices: must be 1..256"), std::string::npos)
      << RefusalOf(config("pursuit", "shot_slices: 0"));
  EXPECT_NE(RefusalOf(config("pursuit", "shot_slices: 257")).find("dispatch.shot_slices"), std::string::npos);
  EXPECT_EQ(ShotSlices(LoadTrainingPlan(config("defending", "shot_slices: 5"), "", std::nullopt).config.dispatch()), 5);
  EXPECT_EQ(RefusalOf(config("defending", "shot_slices_auto: true")), "");
  for (const char* stage : {"keeper", "rotation"}) {
    const std::string message = RefusalOf(config(stage, "shot_slices: 2"));
    EXPECT_NE(message.find(std::string(stage) + ".textproto: dispatch.shot_slices: "), std::string::npos) << message;
    EXPECT_NE(message.find("cannot be evaluated in slices"), std::string::npos) << message;
    EXPECT_NE(RefusalOf(config(stage, "shot_slices_auto: true")).find("dispatch.shot_slices_auto"), std::string::npos);
    EXPECT_EQ(RefusalOf(config(stage, "shot_slices: 1")), "") << "one slice is the evaluation whole";
  }
  pb::DispatchSettings d;
  SetShotSlices("auto", "--shot-slices", d);
  EXPECT_EQ(ShotSlices(d), 0);
  SetShotSlices("12", "--shot-slices", d);
  EXPECT_EQ(ShotSlices(d), 12);
  EXPECT_THROW(SetShotSlices("two", "--shot-slices", d), InputError);
  EXPECT_THROW(SetShotSlices("-3", "--shot-slices", d), InputError);
}

}  // namespace
}  // namespace cgnp
