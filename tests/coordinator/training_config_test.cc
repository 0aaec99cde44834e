// Defaults of a training config (coordinator/training_config.cc): each in one place, and a
// field whose 0 is a valid value (`optional` in training.proto) takes it only when unset.
#include "training_config.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "command_runner.h"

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

}  // namespace
}  // namespace cgnp
