#include "cgnp/variables.h"

namespace cgnp {

// The keeper line is the line x = 150 mm + 37.5 mm in front of the left goal line (the front
// edge of the goal area plus half a robot), where a keeper facing north blocks the mouth
// without standing in its own goal area. The worker's geometry uses the same figure.
// Steps follow the resolution of the thesis's saved networks (Appendices A-D): whole degrees
// for the target angles (Section 7.1.3 counts 181 compare values), tenths of a degree for the
// interception angle (86.4), hundredths of a millimetre for distances (113.72, 1620.51).
const std::vector<VariableInfo>& Variables() {
  static const std::vector<VariableInfo> table = {
      {"TargetAngle", "angle from the robot's forward direction to the target, positive when the target is on the robot's right (clockwise)", "deg", -180, 180, 1, true},
      {"AbsTargetAngle", "|TargetAngle|", "deg", 0, 180, 1, true},
      {"TargetDistance", "distance from the robot's centre to the target", "mm", 0, 3000, 0.01, true},
      {"AbsRobotNorthAngle", "angle between the robot's forward direction and north (up the field), unsigned", "deg", 0, 180, 1, false},
      {"RobotLeftGoalDistance", "distance from the robot's centre to the nearest point of the keeper line in front of the left goal", "mm", 0, 3000, 0.01, false},
      {"LeftGoalInterceptDistance", "distance from the robot's centre to the point where the ball's path crosses the keeper line (the line's point level with the ball while the ball is not heading for it; platform.interception)", "mm", 0, 3000, 0.01, false},
      {"RobotLeftGoalInterceptAbsAngle", "unsigned angle from the robot's forward direction to that interception point", "deg", 0, 180, 0.1, false},
      // The two below are not the thesis's: 7.3.4 proposes "new nodes ... to judge the
      // distance to the middle of the goal area", so that a keeper can go home between shots.
      {"RobotLineCentreDistance", "distance from the robot's centre to the middle of the keeper line (the middle of the goal mouth)", "mm", 0, 3000, 0.01, false},
      {"BallLineTime", "time until the ball reaches the keeper line at its present velocity; 10 while it does not head for the line", "s", 0, 10, 0.01, false},
  };
  return table;
}

std::optional<VariableId> FindVariable(std::string_view name) {
  const auto& table = Variables();
  for (size_t i = 0; i < table.size(); ++i)
    if (table[i].name == name) return static_cast<VariableId>(i);
  return std::nullopt;
}

const VariableInfo& Variable(VariableId id) { return Variables().at(id); }

AlleleSet DefaultCompareAlleles(VariableId id) {
  const VariableInfo& info = Variable(id);
  return AlleleSet::Range(info.min, info.max, info.step);
}

std::string VariableNames() {
  std::string names;
  for (const auto& info : Variables()) {
    if (!names.empty()) names += ", ";
    names += info.name;
  }
  return names;
}

}  // namespace cgnp
