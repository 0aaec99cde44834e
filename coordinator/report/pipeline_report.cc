#include "report/pipeline_report.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/heldout.h"
#include "report/markdown.h"
#include "report/stage.h"
#include "report/stage_report.h"
#include "report/stage_run.h"
#include "scenarios/goal_keeper.h"
#include "scenarios/shot_scenarios.h"
#include "scenarios/target_pursuit.h"
#include "scenarios/target_rotation.h"
#include "util/input_error.h"
#include "util/text_file.h"

namespace cgnp::report {
namespace {

namespace fs = std::filesystem;

nlohmann::json ReadJsonFile(const std::string& path) {
  try {
    return nlohmann::json::parse(ReadFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON: " + e.what());
  }
}

double Value(const nlohmann::json& j, const std::string& key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

// One stage folder of the pipeline.
struct StageEntry {
  Stage stage;
  std::string dir;
  std::optional<RunSummary> summary;       // summary.json, when there is one
  std::optional<nlohmann::json> heldout;   // when the stage finished and was reported
  std::string status;                      // summary.json's status ("" without one)
  std::string preset;                      // the preset it was trained with, when it finished
};

// Whether heldout.json stands for the trained network on `seed`.
bool HeldoutCurrent(const std::string& dir, std::uint64_t seed) {
  const std::string heldout = dir + "/heldout.json";
  const std::string best = dir + "/best.textproto";
  if (!fs::is_regular_file(heldout) || !fs::is_regular_file(dir + "/report.md")) return false;
  if (fs::is_regular_file(best) && fs::last_write_time(heldout) < fs::last_write_time(best)) return false;
  const nlohmann::json j = ReadJsonFile(heldout);
  return j.is_object() && j.value("seed", std::uint64_t{0}) == seed;
}

// The held-out results of a finished stage: its heldout.json when current, else its stage
// report written now. A stage reported already is not read again, so that a folder from
// before summary.json named its config reports once `report --stage-dir` has had --config.
void ReportStage(StageEntry& e, std::uint64_t heldout_seed) {
  if (HeldoutCurrent(e.dir, heldout_seed) && e.summary->preset) {
    e.preset = *e.summary->preset;
    e.heldout = ReadJsonFile(e.dir + "/heldout.json");
    return;
  }
  StageRunOptions options;
  options.dir = e.dir;
  options.stage = StageName(e.stage);
  const StageRun run = ReadStageRun(options);
  e.preset = run.preset;
  e.heldout = WriteStageReport(run, heldout_seed);
}

// "yes (+0.4 points)" / "no: 0.6 points short (6 more saves)", for a save-rate target.
std::string SaveRateVerdict(const nlohmann::json& trained, double target, bool& met) {
  const double rate = Value(trained, shot_metric::kSaveRate);
  const double shots = Value(trained, shot_metric::kShots);
  const double points = (rate - target) * 100;
  met = rate + 1e-12 >= target;
  if (met) return "yes (" + std::string(points > 0.0005 ? "+" : "") + Fixed(points, 1) + " points)";
  const double needed = std::ceil(target * shots - 1e-9) - Value(trained, shot_metric::kSaves);
  return "no: " + Fixed(-points, 1) + " points short (" + Fixed(needed, 0) + " more saves of " + Fixed(shots, 0) + ")";
}

struct ResultRow {
  std::string ours, thesis, target, met;
};

ResultRow Results(Stage stage, const nlohmann::json& h) {
  ResultRow row;
  const nlohmann::json& t = h.at("trained");
  switch (stage) {
    case Stage::kPursuit: {
      const nlohmann::json& f = h.at("fuzzy_pursuit");
      const double d = Value(t, kFitness) - Value(f, kFitness);
      row.ours = "fitness " + Significant(Value(t, kFitness), 5) + " vs " + Significant(Value(f, kFitness), 5) +
                 " for the fuzzy engine alone; reached " + Percent(Value(t, pursuit_metric::kReachedShare)) + " vs " +
                 Percent(Value(f, pursuit_metric::kReachedShare));
      row.thesis = "0.7394 vs 0.6539";
      row.target = "trained beats the fuzzy engine alone";
      row.met = d > 0 ? "yes (+" + Significant(d, 3) + ")" : "no: " + Significant(-d, 3) + " below the fuzzy engine";
      break;
    }
    case Stage::kRotation: {
      const nlohmann::json& b = h.at("appendix_b_rotation");
      const double d = Value(t, kFitness) - Value(b, kFitness);
      row.ours = "fitness " + Significant(Value(t, kFitness), 5) + " (final angle " +
                 Fixed(Value(t, rotation_metric::kFinalAngle), 1) + "\u00b0) vs " + Significant(Value(b, kFitness), 5) +
                 " (" + Fixed(Value(b, rotation_metric::kFinalAngle), 1) + "\u00b0) for Appendix B";
      row.thesis = "training fitness 12.3490 (GA), 13.8176 (hill climbing)";
      row.target = "trained beats the thesis's Appendix B network";
      row.met = d > 0 ? "yes (+" + Significant(d, 3) + ")" : "no: " + Significant(-d, 3) + " below Appendix B";
      break;
    }
    case Stage::kDefending: {
      // The thesis's 99.1% counts a save at the first touch: a stage judged under STRICT is
      // set beside it under that rule too, and judged there.
      bool met = false;
      const bool strict = t.contains(shot_metric::kTouchedThenScored);
      const nlohmann::json thesis_rule = UnderThesisRule(t);
      row.ours = Percent(Value(t, shot_metric::kSaveRate)) + " saves of " + Fixed(Value(t, shot_metric::kShots), 0) +
                 (strict ? " under rule strict, " + Percent(Value(thesis_rule, shot_metric::kSaveRate)) +
                               " under the thesis's (a save at the first touch)"
                         : "") +
                 " (Pong keeper " + Percent(Value(h.at("pong_keeper"), shot_metric::kSaveRate)) + ", still keeper " +
                 Percent(Value(h.at("still_keeper"), shot_metric::kSaveRate)) + ")";
      row.thesis = "99.1% (with a manual edit)";
      row.target = strict ? "\u2265 99% saves under the thesis's rule" : "\u2265 99% saves";
      row.met = SaveRateVerdict(thesis_rule, 0.99, met);
      break;
    }
    case Stage::kKeeper: {
      bool met = false;
      const double displacements = Value(t, keeper_metric::kDisplacements), recoveries = Value(t, keeper_metric::kRecoveries);
      row.ours = Percent(Value(t, shot_metric::kSaveRate)) + " saves of " + Fixed(Value(t, shot_metric::kShots), 0) + "; recovered " +
                 Fixed(recoveries, 0) + " of " + Fixed(displacements, 0) + " displacements";
      row.thesis = "91% (cannot get back once displaced)";
      row.target = "\u2265 95% saves and recoveries = displacements";
      const std::string saves = SaveRateVerdict(t, 0.95, met);
      const bool recovered = recoveries >= displacements;
      if (met && recovered) {
        row.met = saves;
      } else {
        row.met = "no:";
        if (!met) row.met += saves.substr(3);
        if (!met && !recovered) row.met += ";";
        if (!recovered) row.met += " " + Fixed(displacements - recoveries, 0) + " displacements not recovered";
      }
      break;
    }
    case Stage::kKeeperThesisConditions: {
      bool met = false;
      row.ours = Percent(Value(t, shot_metric::kSaveRate)) + " saves of " + Fixed(Value(t, shot_metric::kShots), 0) + " (Pong keeper " +
                 Percent(Value(h.at("pong_keeper"), shot_metric::kSaveRate)) + ")";
      row.thesis = "91%";
      row.target = "\u2265 91% (beside the thesis)";
      row.met = SaveRateVerdict(t, 0.91, met);
      break;
    }
  }
  return row;
}

// The preset every stage was trained with ("" when they differ).
std::string CommonPreset(const std::vector<StageEntry>& entries) {
  for (const StageEntry& e : entries)
    if (e.preset != entries.front().preset) return "";
  return entries.front().preset;
}

ResultRow TrainingTime(const std::string& preset, double seconds) {
  const double target = TrainingTimeTarget(preset);
  return ResultRow{Duration(seconds) + " of training, stages summed", "12 h for the keeper stage alone",
                   "\u2264 " + Duration(target) + " (" + preset + " preset, 2 cores)", TrainingTimeVerdict(seconds, target)};
}

std::string StageLink(const StageEntry& e) {
  return "[" + ThesisOf(e.stage).title + "](" + StageName(e.stage) + "/report.md)";
}

}  // namespace

void WritePipelineReport(const std::string& dir_in, std::uint64_t heldout_seed) {
  std::string dir = dir_in;
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  if (dir.empty() || !fs::is_directory(dir))
    throw InputError((dir.empty() ? std::string("--pipeline-dir") : dir) + ": no such pipeline folder");

  std::vector<StageEntry> entries;
  for (Stage stage : AllStages()) {
    const std::string stage_dir = dir + "/" + StageName(stage);
    if (!fs::is_directory(stage_dir)) continue;
    StageEntry e{stage, stage_dir, std::nullopt, std::nullopt, "", ""};
    const std::string summary_path = JoinPath(stage_dir, kSummaryFile);
    if (fs::is_regular_file(summary_path)) {
      e.summary = ReadSummary(summary_path);
      e.status = e.summary->status;
    }
    if (e.summary && e.summary->done()) ReportStage(e, heldout_seed);
    entries.push_back(std::move(e));
  }
  if (entries.empty())
    throw InputError(dir + ": no stage folders in it (" + StageNames() + ")");

  double wall = 0;
  for (const StageEntry& e : entries)
    if (e.summary) wall += e.summary->wall_seconds;

  std::string md = "# CGNP goal keeper: pipeline report\n\n";
  md += "The stages of the thesis's Chapter 7, trained in `" + dir + "`; every result below is a held-out evaluation "
        "on seed " + std::to_string(heldout_seed) + ", which no training run used (goal stages: 1000 shots). Total "
        "training wall time: " + Duration(wall) + " (the stages' wall_seconds summed, " + std::to_string(entries.size()) +
        " stage" + (entries.size() == 1 ? "" : "s") + ").\n\n";
  md += "## Results\n\n";
  Table results({"stage", "ours (held-out)", "thesis", "target", "met?"});
  int met = 0, judged = 0;
  auto judge = [&](const std::string& first_cell, const ResultRow& row) {
    results.Row({first_cell, row.ours, row.thesis, row.target, row.met});
    ++judged;
    if (row.met.rfind("yes", 0) == 0) ++met;
  };
  for (const StageEntry& e : entries) {
    if (!e.heldout) {
      results.Row({StageLink(e), e.status.empty() ? "not trained (no summary.json)" : "did not finish (status " + e.status + ")",
                   "", "", "\u2013"});
      continue;
    }
    judge(StageLink(e) + " (`" + StageName(e.stage) + "`)", Results(e.stage, *e.heldout));
  }
  const std::string preset = CommonPreset(entries);
  const bool all_done = judged == static_cast<int>(entries.size()) && entries.size() == AllStages().size();
  if (all_done && TrainingTimeTarget(preset) > 0) judge("Whole pipeline", TrainingTime(preset, wall));
  md += results.Text() + "\n";
  md += std::to_string(met) + " of " + std::to_string(judged) + " targets met. The thesis's figures come from its own "
        "simulator and shots (Sections 7.1.4, 7.2.4, 7.3.4, 7.4.4); its fitness values are training fitness.\n\n";

  for (const StageEntry& e : entries) {
    const ThesisStage& thesis = ThesisOf(e.stage);
    const std::string name = StageName(e.stage);
    md += "## " + thesis.title + " (`" + name + "`)\n\n";
    if (!e.heldout) {
      md += "Not reported: " + (e.status.empty() ? "no summary.json in `" + name + "/`" : "the run's status is '" + e.status + "'") +
            ".\n\n";
      continue;
    }
    md += "[Stage report](" + name + "/report.md) \u00b7 [best.textproto](" + name + "/best.textproto) \u00b7 [heldout.json](" +
          name + "/heldout.json) \u00b7 thesis Section " + thesis.section + ".\n\n";
    const RunSummary& s = *e.summary;
    Table t({"GA best", "after hill climbing", "local maximum", "evaluations", "wall time"}, {true, true, false, true, true});
    t.Row({Significant(s.ga_best_fitness) + " (thesis " + thesis.ga_best + ")",
           Significant(s.hc_best_fitness) + " (thesis " + thesis.hc_best + ")",
           s.hc_local_max_reached ? "reached" : "not reached", Fixed(static_cast<double>(s.evaluations), 0),
           Duration(s.wall_seconds)});
    md += t.Text() + "\n";
    md += "Fitness (thesis " + thesis.fitness_figure + "):\n\n![fitness](" + name + "/fitness.png)\n\n";
    if (fs::is_regular_file(e.dir + "/network.svg"))
      md += "Network (thesis " + thesis.network_figure + "):\n\n![network](" + name + "/network.svg)\n\n";
    else
      md += "Network (thesis " + thesis.network_figure + "): [network.dot](" + name + "/network.dot).\n\n";
    md += "Episode (thesis " + thesis.episode_figure + "):\n\n![episode](" + name + "/episode.png)\n\n";
  }
  WriteFileAtomically(dir + "/report.md", md);
}

double TrainingTimeTarget(const std::string& preset) {
  if (preset == "quick") return 10 * 60;
  if (preset == "thesis") return 90 * 60;   // issue 15: with nothing else running
  return 0;
}

std::string TrainingTimeVerdict(double seconds, double target) {
  if (seconds <= target) return "yes (" + Duration(target - seconds) + " to spare)";
  return "no: " + Duration(seconds - target) + " over (" + Fixed(seconds / target, 2) + " x)";
}

}  // namespace cgnp::report
