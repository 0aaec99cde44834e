#include "dashboard/replay.h"

#include <string>

#include "dashboard/acting_node.h"
#include "scenarios/evaluation.h"
#include "scenarios/scenario_config.h"
#include "scenarios/scenario_types.h"
#include "scenarios/shot_scenarios.h"
#include "scenarios/target_pursuit.h"
#include "sim/geometry.h"
#include "sim/robot.h"
#include "sim/sensors.h"
#include "sim/world.h"
#include "util/input_error.h"

namespace cgnp {
namespace {

using nlohmann::json;

// Keeps the frames of one stretch of an evaluation: from frame `first` on, and, when `cut`
// is not negative, only after `cut` cuts and before the next. The trace runs throughout, so
// that a stretch whose first executions run no processing node still knows the node whose
// wheel commands the robot carries out; a cut (a reset) forgets it.
class ReplayRecorder : public EpisodeRecorder {
 public:
  ReplayRecorder(long first, int cut) : first_(first), cut_(cut) {}

  void Frame(const sim::SoccerWorld& world) override {
    const bool keep = Keeping();
    ++seen_;
    const ActingNode::Execution execution = acting_.Take();
    if (!execution.acted.empty()) acted_ = execution.acted;
    if (!keep) return;
    if (frames_.size() >= static_cast<std::size_t>(kMaxReplayFrames)) {
      truncated_ = true;
      return;
    }
    const sim::Pose robot = sim::PoseOf(world.robot(0));
    const auto [left, right] = world.wheels(0);
    const b2Vec2 ball = world.ball(0).GetPosition();
    frames_.push_back({{"r", {robot.x_mm, robot.y_mm, robot.heading_deg}},
                       {"w", {left, right}},
                       {"b", {sim::ToMm(ball.x), sim::ToMm(ball.y)}},
                       {"x", execution.executed},
                       {"n", acted_.empty() ? json(nullptr) : json(acted_)},
                       {"ran", execution.ran}});
    touched_ = world.touched(0);
  }

  void Cut() override {
    ++cuts_;
    acted_.clear();
  }
  TraceSink* trace() override { return &acting_; }

  json frames() const { return frames_; }
  bool truncated() const { return truncated_; }
  bool touched() const { return touched_; }   // at the last frame kept

 private:
  bool Keeping() const { return seen_ >= first_ && (cut_ < 0 || cuts_ == cut_); }

  long first_;
  int cut_;
  long seen_ = 0;
  int cuts_ = 0;
  ActingNode acting_;
  std::string acted_;
  json frames_ = json::array();
  bool truncated_ = false;
  bool touched_ = false;
};

json Field(const pb::Scenario& scenario) {
  using namespace sim::field;
  return {{"half_length", kHalfLength},
          {"half_width", kHalfWidth},
          {"goal_half_mouth", kGoalHalfMouth},
          {"goal_depth", kGoalDepth},
          {"keeper_line_x", sim::sensing::KeeperLineX(PlatformOf(scenario))},
          {"keeper_line_half_length", kKeeperLineHalfLength},
          {"robot_half_size", sim::robot::kHalfSize},
          {"ball_radius", sim::ball::kRadius}};
}

// Which of the outcomes `before` and `after` differ in.
std::string ShotOutcomeBetween(const Evaluation& before, const Evaluation& after) {
  for (const char* outcome : {shot_metric::kSaves, shot_metric::kGoals, shot_metric::kTimeouts})
    if (after.Metric(outcome) > before.Metric(outcome))
      return std::string(outcome) == shot_metric::kSaves ? "save" : std::string(outcome) == shot_metric::kGoals ? "goal" : "timeout";
  return "";
}

void CheckIndex(int index, int count, const std::string& unit) {
  if (index < 0 || index >= count)
    throw InputError("no " + unit.substr(0, unit.size() - 1) + " " + std::to_string(index) + ": the scenario has " +
                     std::to_string(count) + " " + unit + " (0.." + std::to_string(count - 1) + ")");
}

}  // namespace

json Replay(const Network& network, const pb::Scenario& scenario, std::uint64_t seed, int index) {
  const ScenarioType* type = FindScenarioType(scenario.kind_case());
  if (type == nullptr) throw InputError("the scenario names no kind");
  const ScenarioSize size = type->size(scenario);
  json answer = {{"scenario", type->name}, {"unit", size.unit}, {"index", index}, {"count", size.count},
                 {"seed", seed}, {"step_s", sim::kStepSeconds}, {"field", Field(scenario)}};
  if (type->set_shots) {
    CheckIndex(index, size.count, size.unit);
    Evaluation before;
    if (index > 0) {
      pb::Scenario first = scenario;
      type->set_shots(first, index);
      before = Evaluate(&network, first, seed);
    }
    pb::Scenario through = scenario;
    type->set_shots(through, index + 1);
    ReplayRecorder recorder(static_cast<long>(before.Metric(shot_metric::kIterations)), -1);
    const Evaluation after = Evaluate(&network, through, seed, &recorder);
    answer.update({{"outcome", ShotOutcomeBetween(before, after)}, {"truncated", recorder.truncated()},
                   {"frames", recorder.frames()}, {"evaluation", EvaluationToJson(after)}});
    return answer;
  }
  if (scenario.kind_case() == pb::Scenario::kTargetPursuit) {
    CheckIndex(index, size.count, size.unit);
    ReplayRecorder recorder(0, index);
    const Evaluation all = Evaluate(&network, scenario, seed, &recorder);
    answer.update({{"outcome", recorder.touched() ? "reached" : "missed"}, {"truncated", recorder.truncated()},
                   {"frames", recorder.frames()}, {"evaluation", EvaluationToJson(all)}});
    return answer;
  }
  throw InputError("no replay of " + type->name + ": replays are of shots (goal_defending, goal_keeper) and pursuit runs");
}

}  // namespace cgnp
