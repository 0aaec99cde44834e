#include "scenarios/scenario_config.h"

#include <gtest/gtest.h>

#include "util/input_error.h"

namespace cgnp {
namespace {

std::string SourcePath(const std::string& relative) { return std::string(CGNP_SOURCE_DIR) + "/" + relative; }

std::string ErrorOf(const std::string& text) {
  try {
    ResolveScenario(ParseScenarioText(text, "s.textproto"), "s.textproto");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScenarioConfigTest, ShippedConfigsLoad) {
  for (const char* name : {"target_pursuit", "target_rotation", "goal_defending", "goal_keeper"})
    EXPECT_NO_THROW(LoadScenario(SourcePath(std::string("configs/scenarios/") + name + ".textproto"))) << name;
}

TEST(ScenarioConfigTest, DefaultsFillEmptyFields) {
  const pb::Scenario s = ResolveScenario(ParseScenarioText("goal_defending {}", "s"), "s");
  EXPECT_EQ(s.goal_defending().shots(), 1000);
  EXPECT_EQ(s.goal_defending().shot().max_speed_mm_s(), 1600);
  EXPECT_EQ(s.platform().robot_top_speed_mm_s(), 1000);
  EXPECT_EQ(s.platform().control_period_steps(), 1);
  // Resolving again changes nothing.
  EXPECT_EQ(ResolveScenario(s, "s").SerializeAsString(), s.SerializeAsString());
}

TEST(ScenarioConfigTest, ThePlatformsDefaultsAreThoseOfPlatformSettings) {
  // One home: an empty platform resolves to what sim::PlatformSettings starts with.
  EXPECT_TRUE(PlatformOf(ResolveScenario(ParseScenarioText("goal_defending {}", "s"), "s")) == sim::PlatformSettings{});
}

TEST(ScenarioConfigTest, ZeroIsAValueWhereItIsValid) {
  // No drag, no damping, no jitter and no grace are settings; unset, each takes its default.
  const pb::Scenario zero = ResolveScenario(
      ParseScenarioText("platform { robot_drag_per_s: 0 ball_drag_per_s: 0 angular_damping: 0 } "
                        "target_pursuit { jitter_mm: 0 jitter_deg: 0 }", "s"), "s");
  EXPECT_EQ(zero.platform().robot_drag_per_s(), 0.0);
  EXPECT_EQ(zero.platform().ball_drag_per_s(), 0.0);
  EXPECT_EQ(zero.platform().angular_damping(), 0.0);
  EXPECT_EQ(zero.target_pursuit().jitter_mm(), 0.0);
  EXPECT_EQ(zero.target_pursuit().jitter_deg(), 0.0);
  const pb::Scenario unset = ResolveScenario(ParseScenarioText("target_pursuit {}", "s"), "s");
  EXPECT_EQ(unset.platform().robot_drag_per_s(), 2.0);
  EXPECT_EQ(unset.platform().ball_drag_per_s(), 0.25);
  EXPECT_EQ(unset.platform().angular_damping(), 0.1);
  EXPECT_EQ(unset.target_pursuit().jitter_mm(), 60.0);
  EXPECT_EQ(unset.target_pursuit().jitter_deg(), 20.0);
  const auto grace = [](const std::string& keeper) {
    return ResolveScenario(ParseScenarioText("goal_keeper { " + keeper + " }", "s"), "s").goal_keeper().displacement_grace_s();
  };
  EXPECT_EQ(grace("displacement_grace_s: 0"), 0.0);
  EXPECT_EQ(grace(""), 3.0);
  // Resolving a resolved scenario with zeros changes nothing either.
  EXPECT_EQ(ResolveScenario(zero, "s").SerializeAsString(), zero.SerializeAsString());
}

TEST(ScenarioConfigTest, AnOverrideOfZeroOverrides) {
  // Scenario overrides and presets merge messages: an explicit 0 is set, so it merges.
  pb::Scenario s = LoadScenario(SourcePath("configs/scenarios/goal_defending.textproto"));
  s.MergeFrom(ParseScenarioText("platform { ball_drag_per_s: 0 }", "o"));
  EXPECT_EQ(ResolveScenario(s, "s").platform().ball_drag_per_s(), 0.0);
}

TEST(ScenarioConfigTest, ShippedFilesSayTheDefaults) {
  // The files document the defaults by stating them: resolving an empty scenario of the
  // same kind must give the same settings.
  for (const char* name : {"target_pursuit", "target_rotation", "goal_defending"}) {
    const pb::Scenario file = LoadScenario(SourcePath(std::string("configs/scenarios/") + name + ".textproto"));
    pb::Scenario empty;
    empty.CopyFrom(file);
    empty.clear_platform();
    if (empty.has_target_pursuit()) empty.mutable_target_pursuit()->Clear();
    if (empty.has_target_rotation()) empty.mutable_target_rotation()->Clear();
    if (empty.has_goal_defending()) empty.mutable_goal_defending()->Clear();
    EXPECT_EQ(ResolveScenario(empty, "s").SerializeAsString(), file.SerializeAsString()) << name;
  }
}

TEST(ScenarioConfigTest, BadSettingsNameTheFileAndField) {
  EXPECT_NE(ErrorOf("goal_defending { shots: -5 }").find("s.textproto: goal_defending.shots"), std::string::npos);
  EXPECT_NE(ErrorOf("target_pursuit { ball_positions: 6 }").find("target_pursuit.ball_positions"), std::string::npos);
  EXPECT_NE(ErrorOf("goal_keeper { displacement_probability: 1.5 }").find("displacement_probability"), std::string::npos);
  EXPECT_NE(ErrorOf("goal_keeper { goal_penalty: -40 }").find("goal_keeper.goal_penalty: -40 is out of range"), std::string::npos);
  EXPECT_NE(ErrorOf("platform { robot_top_speed_mm_s: nan } goal_defending {}").find("robot_top_speed_mm_s"), std::string::npos);
  EXPECT_NE(ErrorOf("platform { intercept_lead_mm: -5 } goal_defending {}").find("platform.intercept_lead_mm: -5 is out of range"),
            std::string::npos);
  EXPECT_NE(ErrorOf("platform { intercept_reach_mm: 1000 } goal_defending {}").find("platform.intercept_reach_mm: 1000 is out of range"),
            std::string::npos);
  EXPECT_NE(ErrorOf("goal_defending { shot { min_speed_mm_s: 2000 max_speed_mm_s: 1000 } }").find("max_speed_mm_s"), std::string::npos);
  EXPECT_NE(ErrorOf("").find("no scenario"), std::string::npos);
  EXPECT_EQ(ErrorOf("goal_defending { bogus: 1 }").rfind("s.textproto:1:", 0), 0u);
}

}  // namespace
}  // namespace cgnp
