#ifndef CGNP_CGNP_VARIABLES_H_
#define CGNP_CGNP_VARIABLES_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cgnp/allele_set.h"

namespace cgnp {

// Index of a variable in the registry below.
using VariableId = int;

// One environment variable a node can read. The simulation fills the values; this table is
// the contract between the two, and the documentation of it (README, "Environment
// variables"). Everything is in millimetres, degrees and seconds.
struct VariableInfo {
  std::string_view name;
  std::string_view meaning;
  std::string_view unit;
  double min;             // the range the value lies in
  double max;
  double step;            // default increment of an IfStatement's compare gene
  bool target_relative;   // measured to the current target (re-bound by SubNetwork nodes)
};

// The registry: every variable a network may name.
const std::vector<VariableInfo>& Variables();

// The variable called `name`, or nothing.
std::optional<VariableId> FindVariable(std::string_view name);
const VariableInfo& Variable(VariableId id);

// The default allele set for comparing against `id`: its range in its step, ends included.
AlleleSet DefaultCompareAlleles(VariableId id);

// "TargetAngle, AbsTargetAngle, ...": for error messages.
std::string VariableNames();

// The registry's ids, in its order (a test holds the two together).
namespace var {
inline constexpr VariableId kTargetAngle = 0;
inline constexpr VariableId kAbsTargetAngle = 1;
inline constexpr VariableId kTargetDistance = 2;
inline constexpr VariableId kAbsRobotNorthAngle = 3;
inline constexpr VariableId kRobotLeftGoalDistance = 4;
inline constexpr VariableId kLeftGoalInterceptDistance = 5;
inline constexpr VariableId kRobotLeftGoalInterceptAbsAngle = 6;
inline constexpr VariableId kRobotLineCentreDistance = 7;
inline constexpr VariableId kBallLineTime = 8;
}  // namespace var

}  // namespace cgnp

#endif  // CGNP_CGNP_VARIABLES_H_
