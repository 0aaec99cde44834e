#ifndef CGNP_COORDINATOR_REPORT_STAGE_H_
#define CGNP_COORDINATOR_REPORT_STAGE_H_

#include <optional>
#include <string>
#include <vector>

namespace cgnp::report {

// The pipeline's stages (scripts/train.sh), in training order.
enum class Stage { kPursuit, kRotation, kDefending, kKeeper, kKeeperThesisConditions };

// Every stage, in training order.
const std::vector<Stage>& AllStages();

// "pursuit", "rotation", "defending", "keeper", "keeper_thesis_conditions": the names of
// the configs (configs/stages/<name>.textproto) and of the stage folders.
std::string StageName(Stage stage);
std::optional<Stage> StageFromName(const std::string& name);
// "pursuit|rotation|defending|keeper|keeper_thesis_conditions", for messages.
std::string StageNames();

// What the thesis says about a stage (Chapter 7), for the reports.
struct ThesisStage {
  std::string title;             // "Target Pursuit"
  std::string section;           // "7.1"
  std::string what;              // one paragraph: what the stage trains and how it is scored
  std::string network_figure;    // "Figure 7.5"
  std::string episode_figure;    // "Figure 7.6"
  std::string fitness_figure;    // "Figure 7.8"
  std::string result;            // the thesis's result, as a sentence
  std::string ga_best;           // the thesis's training fitness: GA best and after hill climbing
  std::string hc_best;
};
const ThesisStage& ThesisOf(Stage stage);

}  // namespace cgnp::report

#endif  // CGNP_COORDINATOR_REPORT_STAGE_H_
