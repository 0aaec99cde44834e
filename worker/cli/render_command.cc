#include "cli/render_command.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "cgnp/network_io.h"
#include "cli/eval_commands.h"
#include "render/episode_recorder.h"
#include "render/field_picture.h"
#include "scenarios/evaluation.h"
#include "util/input_error.h"

namespace cgnp {
namespace {

// Without --shots, a goal scenario's picture shows this many of its shots.
constexpr int kDrawnShots = 10;

struct RenderOptions {
  std::string network;
  std::string scenario;
  std::string out;
  std::uint64_t seed = kDefaultSeed;
  int shots = 0;   // 0: the scenario's own
};

std::string FileName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

double Metric(const Evaluation& e, const std::string& name) {
  const auto it = e.metrics.find(name);
  return it == e.metrics.end() ? 0.0 : it->second;
}

std::string DrawnShots(int shown, int shots) {
  if (shown == shots) return shots == 1 ? "the one shot" : "all " + std::to_string(shots) + " shots";
  return "the first " + std::to_string(shown) + " of " + std::to_string(shots) + " shots";
}

// The evaluation, with `recorder` seeing what the picture shows; sets `drawn` to what
// that is.
Evaluation Run(const Network& network, const pb::Scenario& scenario, const RenderOptions& options,
               TrailRecorder& recorder, std::string& drawn) {
  const std::uint64_t seed = options.seed;
  switch (scenario.kind_case()) {
    case pb::Scenario::kGoalDefending: {
      // Shots end in cuts: record until the last drawn one's.
      const int shots = scenario.goal_defending().shots();
      const int shown = options.shots > 0 ? shots : std::min(shots, kDrawnShots);
      recorder = TrailRecorder(shown);
      drawn = DrawnShots(shown, shots);
      return Evaluate(&network, scenario, seed, &recorder);
    }
    case pb::Scenario::kGoalKeeper: {
      // The keeper plays on from shot to shot, without cuts. The n-th shot (and
      // displacement) depends only on the seed and n, so the first shots of a shorter run
      // are those of the full one.
      const int shots = scenario.goal_keeper().shots();
      const int shown = options.shots > 0 ? shots : std::min(shots, kDrawnShots);
      drawn = DrawnShots(shown, shots);
      if (shown == shots) return Evaluate(&network, scenario, seed, &recorder);
      pb::Scenario first = scenario;
      first.mutable_goal_keeper()->set_shots(shown);
      Evaluate(&network, first, seed, &recorder);
      return Evaluate(&network, scenario, seed);
    }
    case pb::Scenario::kTargetPursuit: {
      const pb::TargetPursuit& p = scenario.target_pursuit();
      recorder = TrailRecorder(p.columns() * p.rows() * p.headings());   // the first test's runs
      drawn = "test 1 of " + std::to_string(p.ball_positions()) + ": " +
              std::to_string(p.columns() * p.rows() * p.headings()) + " runs";
      return Evaluate(&network, scenario, seed, &recorder);
    }
    case pb::Scenario::kTargetRotation:
      drawn = std::to_string(scenario.target_rotation().robots()) + " robots";
      return Evaluate(&network, scenario, seed, &recorder);
    case pb::Scenario::KIND_NOT_SET: break;
  }
  throw InputError(options.scenario + ": the scenario names no scenario");
}

std::string ScenarioName(const pb::Scenario& scenario) {
  switch (scenario.kind_case()) {
    case pb::Scenario::kGoalDefending: return "goal_defending";
    case pb::Scenario::kGoalKeeper: return "goal_keeper";
    case pb::Scenario::kTargetPursuit: return "target_pursuit";
    case pb::Scenario::kTargetRotation: return "target_rotation";
    case pb::Scenario::KIND_NOT_SET: break;
  }
  return "?";
}

// What the evaluation measured that a reader wants first: the fitness and how many saves
// (or reached balls).
std::string Results(const pb::Scenario& scenario, const Evaluation& e) {
  std::string text = "fitness " + Format("%.6g", e.fitness);
  switch (scenario.kind_case()) {
    case pb::Scenario::kGoalDefending:
    case pb::Scenario::kGoalKeeper:
      text += ", save_rate " + Format("%.3f", Metric(e, "save_rate")) + " (" + Format("%.0f", Metric(e, "saves")) +
              " saves, " + Format("%.0f", Metric(e, "goals")) + " goals, " + Format("%.0f", Metric(e, "timeouts")) +
              " time-outs)";
      if (scenario.kind_case() == pb::Scenario::kGoalKeeper && Metric(e, "displacements") > 0)
        text += ", recovered " + Format("%.0f", Metric(e, "recoveries")) + " of " +
                Format("%.0f", Metric(e, "displacements")) + " displacements";
      break;
    case pb::Scenario::kTargetPursuit:
      text += ", reached " + Format("%.0f", Metric(e, "reached")) + " of " + Format("%.0f", Metric(e, "runs")) +
              " (mean time " + Format("%.2f", Metric(e, "mean_time_to_reach_s")) + " s)";
      break;
    case pb::Scenario::kTargetRotation:
      text += ", final |angle to ball| " + Format("%.1f", Metric(e, "final_abs_angle_deg_mean")) + "\u00b0 on average";
      break;
    case pb::Scenario::KIND_NOT_SET: break;
  }
  return text;
}

int RunRender(const RenderOptions& options) {
  if (!PictureFormatOf(options.out)) throw InputError(options.out + ": a picture must be an .svg or .png file");
  const pb::Scenario scenario = ScenarioOf(options.scenario, options.shots);
  std::unique_ptr<Network> network = LoadNetwork(options.network);
  TrailRecorder recorder;
  std::string drawn;
  const Evaluation evaluation = Run(*network, scenario, options, recorder, drawn);
  PictureCaption caption;
  caption.title = ScenarioName(scenario) + ": " + FileName(options.network);
  caption.lines = {Results(scenario, evaluation),
                   "seed " + std::to_string(options.seed) + "; drawn: " + drawn};
  WriteFieldPicture(options.out, recorder, caption);
  return 0;
}

}  // namespace

void AddRenderCommand(CLI::App& app, Command& chosen) {
  auto render = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Draw the field and an episode of a scenario (.svg or .png)");
  cmd->add_option("--network", render->network, "Network file (text format or thesis XML)")->required();
  cmd->add_option("--scenario", render->scenario, "Scenario file (configs/scenarios/*.textproto)")->required();
  cmd->add_option("--out", render->out, "Picture to write, FILE.svg or FILE.png (written whole or not at all)")
      ->required();
  cmd->add_option("--seed", render->seed, "Seed of the scenario's random draws (default 0)");
  cmd->add_option("--shots", render->shots,
                  "Number of shots, evaluated and drawn (goal scenarios only; default: the scenario's, "
                  "the first 10 drawn)")
      ->check(CLI::PositiveNumber);
  cmd->callback([render, &chosen] { chosen = [render] { return RunRender(*render); }; });
}

}  // namespace cgnp
