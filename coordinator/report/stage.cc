#include "report/stage.h"

namespace cgnp::report {
namespace {

const ThesisStage kPursuit{
    "Target Pursuit",
    "7.1",
    "Robots start from a grid of places and headings and drive to a ball; Equation 7.1 rewards "
    "reaching it soon and facing it, penalises turning away, and weighs in the worst robot. The "
    "network improves the genetic-fuzzy pursuit engine (not optimised) with two primitive nodes: an "
    "IfStatement on AbsTargetAngle and a rotate-only SetWheels mirrored for targets on the left. The "
    "genes are the comparison, the compare angle and one spin speed (724,362 solutions); the "
    "connections are fixed. The trained network is set beside the fuzzy engine alone "
    "(configs/networks/fuzzy_pursuit.textproto).",
    "Figure 7.5",
    "Figure 7.6",
    "Figure 7.8",
    "fitness 0.7394 for the CGNP network against 0.6539 for the genetic-fuzzy engine alone (best of 14 runs)",
    "0.69516",
    "0.73947"};

const ThesisStage kRotation{
    "Target Rotation",
    "7.2",
    "Robots at random places and headings may only turn on the spot and must face the ball, using "
    "nothing but IfStatements on AbsTargetAngle and rotate-only, mirrored SetWheels; every connection "
    "and every node's data is optimised, a very large solution space. Equation 7.2 penalises the "
    "angle to the ball over the whole run, the final angle, and the worst robot. The trained network "
    "is set beside the thesis's own (Appendix B, configs/networks/appendix_b_rotation.textproto).",
    "Figure 7.10",
    "Figure 7.11",
    "Figure 7.12",
    "training fitness 12.3490 after the GA and 13.8176 after hill climbing; the robots face the ball "
    "but oscillate around it",
    "12.3490",
    "13.8176"};

const ThesisStage kDefending{
    "Goal Defending",
    "7.3",
    "A Pong-like keeper (Figure 7.14) starts in the middle of the goal area facing north and is reset "
    "before every shot; it may only drive forwards and backwards along the goal. Four IfStatements "
    "and five straight-only SetWheels, their data optimised and the connections fixed. Equation 7.3 "
    "charges 40 per goal, the closest distance to the ball in each save, and the mean distance from "
    "where the ball will cross the keeper line. The trained network is set beside a hand-written "
    "Pong keeper (configs/networks/pong_keeper.textproto) and a keeper that never moves "
    "(configs/networks/still_keeper.textproto) on the same shots.",
    "Figure 7.14",
    "Figure 7.13",
    "Figure 7.16",
    "99.1% of the shots saved, by a network with a manual edit (stop within 5 mm of the interception "
    "point, Section 7.3.4)",
    "0.23841",
    "0.23852"};

const ThesisStage kKeeper{
    "Multi-behavioural goal keeper",
    "7.4",
    "The three trained networks become fixed nested nodes of a top network (Target Pursuit re-targeted "
    "to the keeper line, Target Rotation to north, Goal Defending as trained), joined by four "
    "IfStatements; every connection and the judgements' data are optimised. The keeper starts "
    "anywhere in the left quarter of the field with any heading and is never reset (Equation 7.4 adds "
    "the distance to the keeper line and the angle to north). Beyond the thesis, this stage trains "
    "with displacement events (the keeper is thrown out of its area before some shots) and a penalty "
    "for time spent inside the goal, so that it learns to get back, which the thesis's keeper could "
    "not (Section 7.4.4).",
    "Figure 7.18",
    "Figure 7.20",
    "Figure 7.21",
    "91% of 1000 shots saved; it cannot get back to the goal once displaced (Section 7.4.4)",
    "0.12105",
    "0.12163"};

const ThesisStage kKeeperThesisConditions{
    "Multi-behavioural goal keeper, thesis conditions",
    "7.4",
    "The multi-behavioural keeper of Section 7.4 (the three trained networks as nested nodes joined by "
    "four optimised IfStatements), trained as the thesis trained it: no displacement events and no "
    "goal-entry penalty, the keeper starting anywhere in the left quarter and never reset "
    "(Equation 7.4), so that its save rate stands beside the thesis's 91%.",
    "Figure 7.18",
    "Figure 7.20",
    "Figure 7.21",
    "91% of 1000 shots saved",
    "0.12105",
    "0.12163"};

}  // namespace

const std::vector<Stage>& AllStages() {
  static const std::vector<Stage> stages = {Stage::kPursuit, Stage::kRotation, Stage::kDefending, Stage::kKeeper,
                                            Stage::kKeeperThesisConditions};
  return stages;
}

std::string StageName(Stage stage) {
  switch (stage) {
    case Stage::kPursuit: return "pursuit";
    case Stage::kRotation: return "rotation";
    case Stage::kDefending: return "defending";
    case Stage::kKeeper: return "keeper";
    case Stage::kKeeperThesisConditions: return "keeper_thesis_conditions";
  }
  return "?";
}

std::optional<Stage> StageFromName(const std::string& name) {
  for (Stage stage : AllStages())
    if (StageName(stage) == name) return stage;
  return std::nullopt;
}

std::string StageNames() {
  std::string names;
  for (Stage stage : AllStages()) names += (names.empty() ? "" : "|") + StageName(stage);
  return names;
}

const ThesisStage& ThesisOf(Stage stage) {
  switch (stage) {
    case Stage::kPursuit: return kPursuit;
    case Stage::kRotation: return kRotation;
    case Stage::kDefending: return kDefending;
    case Stage::kKeeper: return kKeeper;
    case Stage::kKeeperThesisConditions: return kKeeperThesisConditions;
  }
  return kPursuit;
}

}  // namespace cgnp::report
