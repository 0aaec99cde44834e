#include "render/episode_picture.h"

#include <algorithm>
#include <cstdio>

#include "util/input_error.h"

namespace cgnp {
namespace {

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

}  // namespace

RecordedEpisode RecordEpisode(const Network& network, const pb::Scenario& scenario, std::uint64_t seed,
                              bool all_shots, const std::string& scenario_file) {
  RecordedEpisode episode;
  switch (scenario.kind_case()) {
    case pb::Scenario::kGoalDefending: {
      // Shots end in cuts: record until the last drawn one's.
      const int shots = scenario.goal_defending().shots();
      const int shown = all_shots ? shots : std::min(shots, kDrawnShots);
      episode.trails = TrailRecorder(shown);
      episode.drawn = DrawnShots(shown, shots);
      episode.evaluation = Evaluate(&network, scenario, seed, &episode.trails);
      return episode;
    }
    case pb::Scenario::kGoalKeeper: {
      // The keeper plays on from shot to shot, without cuts. The n-th shot (and
      // displacement) depends only on the seed and n, so the first shots of a shorter run
      // are those of the full one.
      const int shots = scenario.goal_keeper().shots();
      const int shown = all_shots ? shots : std::min(shots, kDrawnShots);
      episode.drawn = DrawnShots(shown, shots);
      if (shown == shots) {
        episode.evaluation = Evaluate(&network, scenario, seed, &episode.trails);
        return episode;
      }
      pb::Scenario first = scenario;
      first.mutable_goal_keeper()->set_shots(shown);
      Evaluate(&network, first, seed, &episode.trails);
      episode.evaluation = Evaluate(&network, scenario, seed);
      return episode;
    }
    case pb::Scenario::kTargetPursuit: {
      const pb::TargetPursuit& p = scenario.target_pursuit();
      episode.trails = TrailRecorder(p.columns() * p.rows() * p.headings());   // the first test's runs
      episode.drawn = "test 1 of " + std::to_string(p.ball_positions()) + ": " +
                      std::to_string(p.columns() * p.rows() * p.headings()) + " runs";
      episode.evaluation = Evaluate(&network, scenario, seed, &episode.trails);
      return episode;
    }
    case pb::Scenario::kTargetRotation:
      episode.drawn = std::to_string(scenario.target_rotation().robots()) + " robots";
      episode.evaluation = Evaluate(&network, scenario, seed, &episode.trails);
      return episode;
    case pb::Scenario::KIND_NOT_SET: break;
  }
  throw InputError(scenario_file + ": the scenario names no scenario");
}

std::string ScenarioKindName(const pb::Scenario& scenario) {
  switch (scenario.kind_case()) {
    case pb::Scenario::kGoalDefending: return "goal_defending";
    case pb::Scenario::kGoalKeeper: return "goal_keeper";
    case pb::Scenario::kTargetPursuit: return "target_pursuit";
    case pb::Scenario::kTargetRotation: return "target_rotation";
    case pb::Scenario::KIND_NOT_SET: break;
  }
  return "?";
}

std::string EpisodeResults(const pb::Scenario& scenario, const Evaluation& e) {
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

PictureCaption EpisodeCaption(const pb::Scenario& scenario, const RecordedEpisode& episode,
                              const std::string& network_name, std::uint64_t seed) {
  PictureCaption caption;
  caption.title = ScenarioKindName(scenario) + ": " + network_name;
  caption.lines = {EpisodeResults(scenario, episode.evaluation),
                   "seed " + std::to_string(seed) + "; drawn: " + episode.drawn};
  return caption;
}

}  // namespace cgnp
