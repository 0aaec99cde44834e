#include "scenarios/scenario_config.h"

#include "scenarios/resolver.h"
#include "scenarios/scenario_types.h"
#include "util/input_error.h"
#include "util/text_file.h"
#include "util/text_proto.h"

namespace cgnp {
namespace {

// The platform's defaults are PlatformSettings' (sim/platform.h, with their reasons); the
// ranges are here. Drag and damping may be 0 (`optional` fields).
void ResolvePlatform(pb::Platform& p, const Resolver& r) {
  using P = pb::Platform;
  const sim::PlatformSettings d;
  r.Resolve(p, &P::robot_top_speed_mm_s, &P::set_robot_top_speed_mm_s, "platform.robot_top_speed_mm_s", d.top_speed_mm_s, 100.0, 5000.0);
  r.Resolve(p, &P::robot_acceleration_mm_s2, &P::set_robot_acceleration_mm_s2, "platform.robot_acceleration_mm_s2", d.acceleration_mm_s2, 100.0, 100000.0);
  r.Resolve(p, &P::robot_mass_kg, &P::set_robot_mass_kg, "platform.robot_mass_kg", d.robot_mass_kg, 0.05, 10.0);
  r.Resolve(p, &P::wheel_track_mm, &P::set_wheel_track_mm, "platform.wheel_track_mm", d.wheel_track_mm, 20.0, 75.0);
  r.Resolve(p, &P::has_robot_drag_per_s, &P::robot_drag_per_s, &P::set_robot_drag_per_s, "platform.robot_drag_per_s", d.robot_drag_per_s, 0.0, 60.0);
  r.Resolve(p, &P::has_ball_drag_per_s, &P::ball_drag_per_s, &P::set_ball_drag_per_s, "platform.ball_drag_per_s", d.ball_drag_per_s, 0.0, 60.0);
  r.Resolve(p, &P::has_angular_damping, &P::angular_damping, &P::set_angular_damping, "platform.angular_damping", d.angular_damping, 0.0, 1.0);
  r.Resolve(p, &P::control_period_steps, &P::set_control_period_steps, "platform.control_period_steps", d.control_period_steps, 1, 600);
  r.Resolve(p, &P::keeper_line_mm, &P::set_keeper_line_mm, "platform.keeper_line_mm", d.keeper_line_mm, 37.5, 350.0);
  r.Resolve(p, &P::keeper_line_half_length_mm, &P::set_keeper_line_half_length_mm, "platform.keeper_line_half_length_mm",
            d.keeper_line_half_length_mm, 50.0, 900.0);
  r.Resolve(p, &P::intercept_lead_mm, &P::set_intercept_lead_mm, "platform.intercept_lead_mm", d.intercept_lead_mm, 0.0, 200.0);
  r.Resolve(p, &P::intercept_reach_mm, &P::set_intercept_reach_mm, "platform.intercept_reach_mm", d.intercept_reach_mm, 0.0, 900.0);
  // Written out, so that a run's config hash names the body and the ball contact its results
  // were measured with.
  if (p.robot_body() == P::ROBOT_BODY_UNSET) p.set_robot_body(P::TWO_PIECES);
  if (p.ball_contact() == P::BALL_CONTACT_UNSET) p.set_ball_contact(P::CONTINUOUS);
}

// Each scenario type resolves its own message (ScenarioType's `resolve`).
void ResolveKind(pb::Scenario& s, const Resolver& r) {
  const ScenarioType* type = FindScenarioType(s.kind_case());
  if (!type) throw InputError(r.file() + ": no scenario: give one of " + ScenarioNames());
  type->resolve(s, r);
}

}  // namespace

pb::Scenario ParseScenarioText(const std::string& text, const std::string& file) {
  pb::Scenario scenario;
  ParseTextProto(text, file, &scenario);
  return scenario;
}

pb::Scenario ResolveScenario(const pb::Scenario& scenario, const std::string& file) {
  pb::Scenario resolved = scenario;
  Resolver resolver(file);
  ResolvePlatform(*resolved.mutable_platform(), resolver);
  ResolveKind(resolved, resolver);
  return resolved;
}

pb::Scenario LoadScenario(const std::string& path) {
  return ResolveScenario(ParseScenarioText(ReadFile(path), path), path);
}

sim::PlatformSettings PlatformOf(const pb::Scenario& resolved) {
  const pb::Platform& p = resolved.platform();
  sim::PlatformSettings s;
  s.top_speed_mm_s = p.robot_top_speed_mm_s();
  s.acceleration_mm_s2 = p.robot_acceleration_mm_s2();
  s.robot_mass_kg = p.robot_mass_kg();
  s.wheel_track_mm = p.wheel_track_mm();
  s.robot_drag_per_s = p.robot_drag_per_s();
  s.ball_drag_per_s = p.ball_drag_per_s();
  s.angular_damping = p.angular_damping();
  s.control_period_steps = p.control_period_steps();
  s.keeper_line_mm = p.keeper_line_mm();
  s.interception = static_cast<sim::PlatformSettings::Interception>(p.interception());
  s.intercept_angle_unwrapped = p.intercept_angle_unwrapped();
  s.keeper_line_half_length_mm = p.keeper_line_half_length_mm();
  s.intercept_lead_mm = p.intercept_lead_mm();
  s.intercept_reach_mm = p.intercept_reach_mm();
  using Body = sim::PlatformSettings::RobotBody;
  s.robot_body = p.robot_body() == pb::Platform::ELEVEN_PIECES                ? Body::kElevenPieces
                 : p.robot_body() == pb::Platform::ELEVEN_PIECES_OUTLINE_MASS ? Body::kElevenPiecesOutlineMass
                                                                              : Body::kTwoPieces;
  s.ball_contact = p.ball_contact() == pb::Platform::DISCRETE ? sim::PlatformSettings::BallContact::kDiscrete
                                                               : sim::PlatformSettings::BallContact::kContinuous;
  return s;
}

}  // namespace cgnp
