#include "report/stage_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <optional>

#include "cgnp/describe.h"
#include "cgnp/network_io.h"
#include "cgnp/thesis_networks.h"
#include "render/episode_picture.h"
#include "render/field_picture.h"
#include "report/heldout.h"
#include "report/markdown.h"
#include "report/network_dot.h"
#include "report/seed_summary.h"
#include "report/training_added.h"
#include "scenarios/goal_keeper.h"
#include "scenarios/scenario_config.h"
#include "scenarios/scenario_types.h"
#include "scenarios/shot_scenarios.h"
#include "scenarios/target_rotation.h"
#include "sim/sensors.h"
#include "util/input_error.h"
#include "util/json_text.h"
#include "util/text_file.h"

namespace cgnp::report {
namespace {

namespace fs = std::filesystem;

pb::Scenario::KindCase ScenarioKindOf(Stage stage) {
  switch (stage) {
    case Stage::kPursuit: return pb::Scenario::kTargetPursuit;
    case Stage::kRotation: return pb::Scenario::kTargetRotation;
    case Stage::kDefending: return pb::Scenario::kGoalDefending;
    case Stage::kKeeper:
    case Stage::kKeeperThesisConditions: return pb::Scenario::kGoalKeeper;
  }
  return pb::Scenario::KIND_NOT_SET;
}

// "1 round", "3 rounds".
std::string Counted(double n, const std::string& singular) {
  return Fixed(n, 0) + " " + singular + (std::lround(n) == 1 ? "" : "s");
}

// "; 1200 in the GA, 396 in hill climbing (per climber: 180, 120, 96)" from the summary, or ""
// for one written before it counted them.
std::string EvaluationShares(const RunSummary& s) {
  if (s.ga_evaluations + s.hc_evaluations != s.evaluations || s.ga_evaluations == 0) return "";
  std::string out = "; " + std::to_string(s.ga_evaluations) + " in the GA, " + std::to_string(s.hc_evaluations) +
                    " in hill climbing";
  if (s.climber_evaluations.empty()) return out;
  out += " (per climber: ";
  for (size_t c = 0; c < s.climber_evaluations.size(); ++c)
    out += (c ? ", " : "") + std::to_string(s.climber_evaluations[c]);
  return out + ")";
}

// "### Hill climbers": each climber's account (summary.json's hc_climbers) and the share of
// hill climbing's evaluations that went to climbers that never improved; "" for a summary
// without them.
std::string ClimbersSection(const RunSummary& s) {
  if (s.climbers.empty()) return "";
  Table table({"climber (start rank)", "start fitness", "end fitness", "end rank", "evaluations", "rounds moved",
               "improved"},
              {true, true, true, true, true, true, false});
  int improved = 0;
  for (const ClimberSummary& c : s.climbers) {
    table.Row({std::to_string(c.start_rank), Significant(c.start_fitness), Significant(c.end_fitness),
               std::to_string(c.end_rank), std::to_string(c.evaluations), std::to_string(c.rounds_moved),
               c.improved() ? "yes" : "no"});
    improved += c.improved();
  }
  const std::uint64_t wasted = EvaluationsOnClimbersThatNeverImproved(s.climbers);
  std::string md = "### Hill climbers\n\n" + table.Text() + "\n";
  md += std::to_string(improved) + " of " + std::to_string(s.climbers.size()) + " climbers improved; " +
        std::to_string(wasted) + " of hill climbing's " + std::to_string(s.hc_evaluations) + " evaluations";
  if (s.hc_evaluations > 0) md += " (" + Percent(static_cast<double>(wasted) / s.hc_evaluations, 1) + ")";
  md += " went to climbers that never improved.\n\n";
  return md;
}

// The name of a scenario kind in messages ("no" for none).
std::string KindName(pb::Scenario::KindCase kind) {
  const ScenarioType* type = FindScenarioType(kind);
  return type ? type->name : "no";
}

// "target_pursuit: 6 × 4 starts ...", as the scenario's type describes it.
std::string DescribeScenario(const pb::Scenario& s) {
  const ScenarioType* type = FindScenarioType(s.kind_case());
  return type ? type->describe(s) : "?";
}

// "Appendix C" for "appendix_c_defending".
std::string AppendixName(const std::string& key) {
  const std::string& name = ThesisNetworkOf(key).name;
  return name.substr(0, name.find(" ("));
}

// How the report names a controller: in its table row (its file follows in brackets) and in
// sentences.
struct ControllerNames {
  std::string row, in_sentences;
};

ControllerNames NamesOf(const std::string& key) {
  static const std::map<std::string, ControllerNames> names = {
      {"template", {"template as written", "template as written"}},
      {"gen0_best", {"best of generation 0", "best of generation 0"}},
      {"ga_best", {"GA best, before hill climbing", "GA best"}},
      {"trained", {"final: trained", "final"}},
      {"pong_keeper", {"hand-written Pong keeper", "Pong keeper"}},
      {"still_keeper", {"keeper that never moves", "still keeper"}},
      {"keeper_home", {"hand-designed top layer that goes home between shots", "hand-designed keeper_home"}},
      {"fuzzy_pursuit", {"genetic-fuzzy engine alone", "fuzzy engine alone"}}};
  if (const auto it = names.find(key); it != names.end()) return it->second;
  if (IsThesisNetwork(key)) return {"thesis's network, in our world: " + AppendixName(key), "thesis's " + AppendixName(key) + " in our world"};
  return {key, key};
}

// The row label of a held-out controller whose file is `path`.
std::string ControllerName(const std::string& key, const std::string& path) {
  return NamesOf(key).row + " (" + fs::path(path).filename().string() + ")";
}

// A ladder row a folder of an older version cannot fill.
std::string AbsentLadderRow(const std::string& key) {
  return key == "gen0_best" ? "best of generation 0: no gen0_best.textproto (trained before the trainer wrote it)"
                            : "GA best: no ga_best.textproto (trained before the trainer wrote it)";
}

double Value(const nlohmann::json& j, const std::string& key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

std::string Count(const nlohmann::json& j, const std::string& key) { return Fixed(Value(j, key), 0); }

// The thesis's held-out save rate for a goal stage.
std::string ThesisSaveRate(Stage stage) { return stage == Stage::kDefending ? "99.1%" : "91%"; }

// A row of the thesis's figures under the held-out table: its first cell and, by metric,
// the figures it has; the other cells are dashes.
struct ThesisRow {
  std::string label;
  std::map<std::string, std::string> figures;
};

std::vector<ThesisRow> ThesisRows(Stage stage) {
  const ThesisStage& thesis = ThesisOf(stage);
  switch (stage) {
    case Stage::kPursuit:
      return {{"**thesis, in its own world**: CGNP network (Section 7.1.4)", {{kFitness, "0.7394"}}},
              {"**thesis, in its own world**: genetic-fuzzy engine alone", {{kFitness, "0.6539"}}}};
    case Stage::kRotation:
      return {{"**thesis, in its own world** (Section 7.2.4, training)", {{kFitness, "GA " + thesis.ga_best + ", hill climbing " + thesis.hc_best}}}};
    case Stage::kDefending:
    case Stage::kKeeper:
    case Stage::kKeeperThesisConditions: break;
  }
  return {{"**thesis, in its own world** (Section " + thesis.section + ")",
           {{shot_metric::kSaveRate, ThesisSaveRate(stage)}, {kFitness, thesis.hc_best + " (training)"}}}};
}

std::string Cell(const nlohmann::json& result, const ReportColumn& column) {
  const double value = Value(result, column.metric);
  std::string text;
  switch (column.shown) {
    case ReportColumn::Shown::kFixed: text = Fixed(value, column.digits); break;
    case ReportColumn::Shown::kPercent: text = Percent(value, column.digits); break;
    case ReportColumn::Shown::kSignificant: text = Significant(value, column.digits); break;
  }
  return column.of.empty() ? text : text + " of " + Count(result, column.of);
}

// The held-out table: the ladder (template, gen-0 best, GA best, final; a row saying so for
// a file an older folder lacks), then the references, in the columns of the scenario's type,
// then the thesis's own-world figures.
std::string HeldoutTable(Stage stage, const ScenarioType& type, const nlohmann::json& heldout,
                         const std::vector<HeldoutController>& controllers) {
  std::vector<std::string> header = {"controller"};
  for (const ReportColumn& column : type.heldout_columns) header.push_back(column.header);
  std::vector<bool> right(header.size(), true);   // numbers, after the controller's name
  right[0] = false;
  Table table(header, right);
  auto controller_row = [&](const HeldoutController& c) {
    std::vector<std::string> row = {ControllerName(c.key, c.path)};
    for (const ReportColumn& column : type.heldout_columns) row.push_back(Cell(heldout.at(c.key), column));
    table.Row(row);
  };
  auto find = [&](const std::string& key) {
    return std::find_if(controllers.begin(), controllers.end(), [&](const HeldoutController& c) { return c.key == key; });
  };
  for (const char* key : kLadderKeys) {
    if (const auto c = find(key); c != controllers.end()) {
      controller_row(*c);
    } else {
      std::vector<std::string> row(header.size(), "\u2013");
      row[0] = AbsentLadderRow(key);
      table.Row(row);
    }
  }
  for (const HeldoutController& c : controllers)
    if (std::find(std::begin(kLadderKeys), std::end(kLadderKeys), c.key) == std::end(kLadderKeys)) controller_row(c);
  for (const ThesisRow& thesis : ThesisRows(stage)) {
    std::vector<std::string> row = {thesis.label};
    for (const ReportColumn& column : type.heldout_columns) {
      const auto it = thesis.figures.find(column.metric);
      row.push_back(it == thesis.figures.end() ? "\u2013" : it->second);
    }
    table.Row(row);
  }
  return table.Text();
}

// What the held-out table says, in a sentence.
std::string HeldoutVerdict(Stage stage, const pb::Scenario& scenario, const nlohmann::json& heldout) {
  const nlohmann::json& t = heldout.at("trained");
  if (MainFigureOf(scenario).rate) {
    const nlohmann::json& pong = heldout.at("pong_keeper");
    const nlohmann::json& still = heldout.at("still_keeper");
    std::string text = "The trained keeper saves " + Percent(Value(t, shot_metric::kSaveRate)) + " of the held-out shots, the Pong keeper " +
                       Percent(Value(pong, shot_metric::kSaveRate)) + " and a keeper that never moves " +
                       Percent(Value(still, shot_metric::kSaveRate)) + " (the thesis: " + ThesisSaveRate(stage) + ").";
    // The thesis counted a save at the first touch; Goal Defending judged under STRICT is
    // also read that way beside it (exact there: every shot has a world of its own).
    if (stage == Stage::kDefending && t.contains(shot_metric::kTouchedThenScored))
      text += " Those figures are under rule strict; under the thesis's rule (a save at the first touch) the trained "
              "keeper saves " + Percent(Value(UnderThesisRule(t), shot_metric::kSaveRate)) + ".";
    if (Value(t, keeper_metric::kDisplacements) > 0)
      text += " It got back into position after " + Count(t, keeper_metric::kRecoveries) + " of " + Count(t, keeper_metric::kDisplacements) +
              " displacements.";
    return text;
  }
  if (stage == Stage::kPursuit) {
    const nlohmann::json& f = heldout.at("fuzzy_pursuit");
    const double d = Value(t, kFitness) - Value(f, kFitness);
    return "On held-out (jittered) starts the trained network scores " + Significant(Value(t, kFitness), 5) +
           " against " + Significant(Value(f, kFitness), 5) + " for the fuzzy engine alone (" +
           (d >= 0 ? "+" : "") + Significant(d, 3) + "; the thesis: 0.7394 against 0.6539).";
  }
  const nlohmann::json& b = heldout.at("appendix_b_rotation");
  return "On held-out robots the trained network scores " + Significant(Value(t, kFitness), 5) + " (final mean angle " +
         Fixed(Value(t, rotation_metric::kFinalAngle), 2) + "\u00b0) against " + Significant(Value(b, kFitness), 5) +
         " (" + Fixed(Value(b, rotation_metric::kFinalAngle), 2) + "\u00b0) for the thesis's Appendix B network.";
}

// The main figure's value as the tables print it: "95.4%" for a rate, "0.23841" otherwise.
std::string FigureText(double value, const MainFigure& figure) {
  if (!std::isfinite(value)) return "\u2013";
  return figure.rate ? Percent(value) : Significant(value, 5);
}

// A spread of the main figure (or a difference) in its unit, unsigned: "1.2 pp", "0.00123".
std::string SpreadText(double value, const MainFigure& figure) {
  if (!std::isfinite(value)) return "\u2013";
  return figure.rate ? Fixed(value * 100, 1) + " pp" : Significant(value, 3);
}

// "save rate" / "fitness", in sentences.
std::string FigureName(const MainFigure& figure) { return figure.rate ? "save rate" : "fitness"; }

// The paragraph under the held-out table: final − X on the main figure for every other
// controller of the table.
std::string WhatTrainingAddedText(const pb::Scenario& scenario, const nlohmann::json& heldout,
                                  const std::vector<HeldoutController>& controllers) {
  const MainFigure figure = MainFigureOf(scenario);
  std::vector<std::string> keys;
  for (const HeldoutController& c : controllers)
    if (c.key != "trained") keys.push_back(c.key);
  const std::vector<Gain> gains = WhatTrainingAdded(heldout, figure, keys);
  std::string text = "**What training added** (final \u2212 X, held-out " + FigureName(figure) +
                     (figure.rate ? ", percentage points" : "") + "):";
  for (size_t i = 0; i < gains.size(); ++i)
    text += std::string(i ? "; " : " ") + NamesOf(gains[i].key).in_sentences + " " + SignedDifference(gains[i].difference, figure);
  return text + ".\n";
}

// The held-out result of `key` in `results`, by the controllers' keys; null when absent.
const nlohmann::json* ResultOf(const std::vector<HeldoutController>& controllers,
                               const std::vector<nlohmann::json>& results, const std::string& key) {
  for (size_t i = 0; i < controllers.size(); ++i)
    if (controllers[i].key == key) return &results[i];
  return nullptr;
}

std::optional<double> MainOf(const nlohmann::json* result, const MainFigure& figure) {
  if (!result || !result->contains(figure.metric)) return std::nullopt;
  return result->at(figure.metric).get<double>();
}

std::string SeedKey(const SeedRun& seed) { return "seed_" + std::to_string(seed.seed) + "/"; }

// heldout.json's "seeds": every seed's ladder on the held-out shots, and their aggregation.
nlohmann::json SeedsJson(const StageRun& run, const nlohmann::json& heldout, const std::vector<HeldoutController>& controllers,
                         const std::vector<nlohmann::json>& results) {
  const MainFigure figure = MainFigureOf(run.plan.definition.scenario());
  nlohmann::json out = {{"count", run.seeds->seeds.size()},
                        {"chosen_by", run.seeds->chosen_by},
                        {"metric", figure.metric},
                        {"runs", nlohmann::json::array()}};
  out["chosen_seed"] = run.seeds->chosen_seed ? nlohmann::json(*run.seeds->chosen_seed) : nlohmann::json(nullptr);
  for (const SeedRun& seed : run.seeds->seeds) {
    nlohmann::json entry = {{"seed", seed.seed}, {"dir", seed.dir}, {"status", seed.status}};
    if (seed.done()) {
      entry["training_fitness"] = seed.best_fitness;
      for (const char* key : {"gen0_best", "ga_best", "trained"})
        if (const nlohmann::json* r = ResultOf(controllers, results, SeedKey(seed) + key)) entry[key] = *r;
    }
    out["runs"].push_back(entry);
  }
  // The aggregation on every judged figure ("by_metric"); the main figure's also at the top.
  out["by_metric"] = nlohmann::json::object();
  for (const MainFigure& judged : JudgedFiguresOf(run.plan.definition.scenario())) {
    std::vector<SeedFigures> figures;
    for (const SeedRun& seed : run.seeds->seeds) {
      if (!seed.done()) continue;
      SeedFigures f;
      f.seed = seed.seed;
      f.training_fitness = seed.best_fitness;
      f.gen0_best = MainOf(ResultOf(controllers, results, SeedKey(seed) + "gen0_best"), judged);
      f.ga_best = MainOf(ResultOf(controllers, results, SeedKey(seed) + "ga_best"), judged);
      f.trained = MainOf(ResultOf(controllers, results, SeedKey(seed) + "trained"), judged).value_or(0);
      figures.push_back(f);
    }
    const std::optional<double> template_value =
        heldout.contains("template") ? std::optional<double>(heldout.at("template").value(judged.metric, 0.0))
                                     : std::nullopt;
    out["by_metric"][judged.metric] = SeedSummaryJson(SummarizeSeeds(figures, template_value));
  }
  out.update(out["by_metric"][figure.metric]);
  return out;
}

// "Across N training seeds": per seed a row, mean ± sd and best, and the paired comparisons.
std::string SeedsSection(const StageRun& run, const nlohmann::json& seeds) {
  const MainFigure figure = MainFigureOf(run.plan.definition.scenario());
  auto number = [](const nlohmann::json& j, const char* key) {
    return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : std::nan("");
  };
  auto main = [&](const nlohmann::json& entry, const char* key) {
    return entry.contains(key) ? number(entry.at(key), figure.metric.c_str()) : std::nan("");
  };
  const size_t n = seeds.at("runs").size();
  std::string md = "## Across " + std::to_string(n) + " training seeds\n\n";
  md += "Every seed's networks (`seed_<S>/`, [seeds.json](seeds.json)) on the same held-out shots as above; held-out " +
        FigureName(figure) + ". The stage's own files are seed " +
        (seeds.at("chosen_seed").is_null() ? std::string("?") : std::to_string(seeds.at("chosen_seed").get<std::uint64_t>())) +
        "'s, chosen by " + seeds.value("chosen_by", std::string("?")) + ", never by held-out results.\n\n";
  Table table({"seed", "training fitness", "gen-0 best", "GA best", "final"}, {false, true, true, true, true});
  std::vector<double> training;
  for (const nlohmann::json& entry : seeds.at("runs")) {
    const std::string seed = std::to_string(entry.at("seed").get<std::uint64_t>());
    if (entry.value("status", std::string()) != kStatusDone) {
      table.Row({seed, "not finished (status " + entry.value("status", std::string("?")) + ")", "", "", ""});
      continue;
    }
    training.push_back(number(entry, "training_fitness"));
    table.Row({seed, Significant(training.back(), 5), FigureText(main(entry, "gen0_best"), figure),
               FigureText(main(entry, "ga_best"), figure), FigureText(main(entry, "trained"), figure)});
  }
  const Spread t = SpreadOf(training);
  auto spread = [&](const char* key) {
    const nlohmann::json& s = seeds.at(key);
    return FigureText(number(s, "mean"), figure) + " \u00b1 " + SpreadText(number(s, "sd"), figure);
  };
  auto best = [&](const char* key) { return FigureText(number(seeds.at(key), "best"), figure); };
  table.Row({"mean \u00b1 sd", Significant(t.mean, 5) + " \u00b1 " + (t.n > 1 ? Significant(t.sd, 3) : "\u2013"),
             spread("gen0_best"), spread("ga_best"), spread("trained")});
  table.Row({"best", Significant(t.best, 5), best("gen0_best"), best("ga_best"), best("trained")});
  md += table.Text() + "\n";
  Table paired({"comparison", "mean difference", "paired standard error", "seeds",
                "beats by more than the paired standard error"},
               {false, true, true, true, false});
  for (const MainFigure& judged : JudgedFiguresOf(run.plan.definition.scenario())) {
    if (!seeds.contains("by_metric") || !seeds.at("by_metric").contains(judged.metric)) continue;
    const nlohmann::json& by = seeds.at("by_metric").at(judged.metric);
    for (const auto& [key, label] : {std::pair{"final_minus_gen0_best", "final \u2212 gen-0 best"},
                                     std::pair{"final_minus_template", "final \u2212 template as written"}}) {
      const nlohmann::json& p = by.at(key);
      const double mean = number(p, "mean");
      paired.Row({label + (" (" + FigureName(judged) + ")"),
                  std::isfinite(mean) ? SignedDifference(mean, judged) : "\u2013",
                  SpreadText(number(p, "paired_se"), judged), std::to_string(p.value("n", 0)),
                  p.value("beats", false) ? "yes" : "no"});
    }
  }
  md += paired.Text() + "\n";
  md += "sd is the sample standard deviation over seeds; the paired standard error is the sd of the per-seed "
        "differences over \u221aN (the template is one network for every seed: only the GA seed varies).\n\n";
  return md;
}

std::string Report(const StageRun& run, const nlohmann::json& heldout, const std::vector<HeldoutController>& controllers,
                   const Network& network, const std::string& network_note, const Evaluation& episode_eval,
                   const std::string& episode_drawn) {
  const ThesisStage& thesis = ThesisOf(run.stage);
  const pb::TrainingConfig& config = run.plan.config;
  const pb::Scenario& scenario = run.plan.definition.scenario();
  const ScenarioType& type = *FindScenarioType(scenario.kind_case());   // WriteStageReport checked it
  const RunSummary& s = run.summary;
  std::string md = "# " + thesis.title + " \u2014 stage `" + StageName(run.stage) + "`\n\n";
  md += thesis.what + "\n\n";
  md += "Thesis Section " + thesis.section + ": network " + thesis.network_figure + ", episode " + thesis.episode_figure +
        ", fitness " + thesis.fitness_figure + "; result: " + thesis.result + ".\n\n";

  md += "## Settings\n\n";
  Table settings({"setting", "value"});
  settings.Row({"config", "`" + run.config_path + "`, " + (run.preset.empty() ? "no preset" : "preset `" + run.preset + "`") +
                              " (from " + run.derived_from + ")"});
  settings.Row({"genetic algorithm", "population " + std::to_string(config.ga().population()) + " \u00d7 " +
                                         std::to_string(config.ga().generations()) + " generations, p_crossover " +
                                         Significant(config.ga().p_crossover()) + ", p_mutation " +
                                         Significant(config.ga().p_mutation()) +
                                         (config.ga().elitism() ? ", elitism" : "")});
  settings.Row({"hill climbing", config.hill_climbing().enabled()
                                     ? "top " + Percent(config.hill_climbing().top_fraction(), 0) +
                                           " of the final population, at most " +
                                           Counted(config.hill_climbing().max_rounds(), "round") + "; " +
                                           std::to_string(run.hc_rounds()) + " run"
                                     : "off"});
  settings.Row({"genes", std::to_string(run.plan.definition.genome_length())});
  settings.Row({"training scenario", DescribeScenario(scenario) + "; evaluation seed " +
                                         std::to_string(run.plan.definition.evaluation_seed())});
  settings.Row({"evaluations", Fixed(static_cast<double>(s.evaluations), 0) + " (distinct genomes)" +
                                   EvaluationShares(s)});
  settings.Row({"wall time", Duration(s.wall_seconds) +
                                 (s.workers_seen > 0 ? ", " + Counted(s.workers_seen, "worker") + " seen" : "")});
  md += settings.Text() + "\n";

  md += "## Training\n\n";
  const double ga = s.ga_best_fitness, hc = s.hc_best_fitness;
  const double best = s.best_fitness;
  const bool local_max = s.hc_local_max_reached;
  Table training({"", "ours", "thesis"}, {false, true, true});
  if (s.template_fitness)   // the GA started from the template's own design
    training.Row({"the template as written (first individual)", Significant(*s.template_fitness), ""});
  training.Row({"GA best", Significant(ga), thesis.ga_best});
  training.Row({"after hill climbing", Significant(hc) + (ga != 0 ? " (" + std::string(hc >= ga ? "+" : "") +
                                                                       Percent((hc - ga) / std::fabs(ga), 2) + ")"
                                                                 : ""),
                thesis.hc_best});
  training.Row({"best", Significant(best), ""});
  training.Row({"hill climbing reached a local maximum",
                local_max ? "yes, after " + Counted(run.hc_rounds(), "round")
                          : "no: stopped after " + Counted(run.hc_rounds(), "round") + " (max_rounds)",
                ""});
  md += training.Text() + "\n";
  md += ClimbersSection(s);
  if (!s.best_metrics.empty()) {
    md += "The best individual in training:";
    bool first = true;
    for (const std::string& key : HeldoutMetrics(scenario)) {
      const auto metric = s.best_metrics.find(key);
      if (metric == s.best_metrics.end()) continue;
      md += std::string(first ? " " : ", ") + key + " " + Significant(metric->second, 5);
      first = false;
    }
    md += ".\n\n";
  }
  md += "![Maximum and mean fitness per generation](fitness.png)\n\n";
  md += "Maximum and mean fitness of each GA generation, then of each hill-climbing round after the dashed line, as "
        "thesis " + thesis.fitness_figure + " ([SVG](fitness.svg), [data](generations.csv)).\n\n";

  md += "## Network\n\n";
  if (network_note.empty()) md += "![The trained network](network.svg)\n\n";
  else md += "_" + network_note + "._\n\n";
  md += "The trained network, as thesis " + thesis.network_figure +
        " ([network.dot](network.dot)): judgements yellow (true/false edges), wheel settings blue, fuzzy engines "
        "green, nested networks as boxes around their nodes; nodes the start node never reaches dashed and grey.";
  const nlohmann::json described = DescribeNetwork(network);
  std::vector<std::string> unreached;
  for (const nlohmann::json& n : described["nodes"])
    if (!n.value("reachable", true)) unreached.push_back(n.value("path", "?"));
  if (unreached.empty()) {
    md += " The start node reaches every node.\n\n";
  } else {
    md += " Never reached: ";
    for (size_t i = 0; i < unreached.size(); ++i) md += (i ? ", `" : "`") + unreached[i] + "`";
    md += ".\n\n";
  }
  md += "[best.textproto](best.textproto), self-contained:\n\n" + CodeBlock(ReadFile(run.best_path), "protobuf") + "\n";

  md += "## Episode\n\n![An episode of the trained network](episode.png)\n\n";
  md += "The trained network in the training scenario (evaluation seed " +
        std::to_string(run.plan.definition.evaluation_seed()) + "; drawn: " + episode_drawn + "), as thesis " +
        thesis.episode_figure + ": " + EpisodeResults(scenario, episode_eval) + ".\n\n";

  md += "## Held-out evaluation\n\n";
  md += "Seed " + std::to_string(heldout.value("seed", std::uint64_t{0})) + ", never used in training (which used " +
        std::to_string(run.plan.definition.evaluation_seed()) + "); every controller faces the same ";
  const std::string unit = type.size(scenario).unit;
  md += std::to_string(heldout.value(unit, 0)) + " " + unit;
  md += " ([heldout.json](heldout.json)). " + HeldoutVerdict(run.stage, run.plan.definition.scenario(), heldout) + "\n\n";
  md += HeldoutTable(run.stage, type, heldout, controllers) + "\n";
  md += WhatTrainingAddedText(run.plan.definition.scenario(), heldout, controllers) + "\n";
  md += "The thesis's own-world figures come from its own simulator and shots; ours from this platform (the fitness of "
        "the thesis row is its training fitness). Rows \"thesis's network, in our world\" are the thesis's saved "
        "networks evaluated here (docs/CALIBRATION.md).\n";
  if (heldout.contains("seeds")) md += "\n" + SeedsSection(run, heldout.at("seeds"));
  return md;
}

}  // namespace

nlohmann::json WriteStageReport(const StageRunOptions& options, std::uint64_t heldout_seed) {
  return WriteStageReport(ReadStageRun(options), heldout_seed);
}

nlohmann::json WriteStageReport(const StageRun& run, std::uint64_t heldout_seed) {
  const pb::Scenario& scenario = run.plan.definition.scenario();
  if (scenario.kind_case() != ScenarioKindOf(run.stage))
    throw InputError(run.config_path + ": stage " + StageName(run.stage) + " wants a " +
                     KindName(ScenarioKindOf(run.stage)) + " scenario, but the config's is " +
                     KindName(scenario.kind_case()));
  if (heldout_seed == run.plan.definition.evaluation_seed())
    throw InputError("--heldout-seed " + std::to_string(heldout_seed) + ": " + run.config_path +
                     " trains on that evaluation seed; choose another");

  const std::unique_ptr<Network> network = LoadNetwork(run.best_path);
  // The ladder (the template as the plan resolved it, then the folder's networks), then the
  // references; then every seed's ladder, on the same shots, for heldout.json's "seeds".
  std::vector<HeldoutController> controllers = {
      {"template", JoinPath(DirectoryOf(run.config_path), run.plan.config.network()), run.plan.definition.network()}};
  for (auto& c : RunControllers(run.dir)) controllers.push_back(std::move(c));
  for (auto& c : ReferenceControllers(run.stage, run.configs_dir)) {
    if (!fs::is_regular_file(c.path)) throw InputError(c.path + ": missing (a reference network of the held-out evaluation)");
    controllers.push_back(std::move(c));
  }
  std::vector<HeldoutController> all = controllers;
  if (run.seeds)
    for (const SeedRun& seed : run.seeds->seeds)
      if (seed.done())
        for (auto& c : RunControllers(JoinPath(run.dir, seed.dir), SeedKey(seed))) all.push_back(std::move(c));

  // The held-out evaluation and the episode take the time: run them side by side.
  const pb::Scenario heldout_scenario = HeldoutScenario(scenario, LoadTrainingScenario(run.config_path, "").scenario);
  auto heldout_future = std::async(std::launch::async, [&] {
    return EvaluateControllers(heldout_scenario, all, heldout_seed);
  });
  const std::uint64_t episode_seed = run.plan.definition.evaluation_seed();
  const RecordedEpisode episode = RecordEpisode(*network, scenario, episode_seed, false, run.config_path);
  const std::vector<nlohmann::json> results = heldout_future.get();
  nlohmann::json heldout = HeldoutJson(run.stage, heldout_scenario, heldout_seed, controllers, results);
  if (run.seeds) heldout["seeds"] = SeedsJson(run, heldout, all, results);

  const ThesisStage& thesis = ThesisOf(run.stage);
  FitnessPlot plot;
  plot.title = thesis.title + ": fitness per generation (cf. thesis " + thesis.fitness_figure + ")";
  plot.ga_generations = run.ga_generations();
  for (const std::vector<GenerationRow>& rows : run.seed_rows)
    if (!rows.empty()) plot.seed_rows.push_back(rows);
  WriteFitnessPlots(run.dir + "/fitness.png", run.dir + "/fitness.svg", run.rows, plot);

  WriteFileAtomically(run.dir + "/network.dot",
                      NetworkToDot(*network, thesis.title + ": the trained network (" + StageName(run.stage) +
                                                 "/best.textproto)"));
  const std::string network_svg = run.dir + "/network.svg";
  const std::string network_note = RenderDotSvg(run.dir + "/network.dot", network_svg);
  if (!network_note.empty()) {
    std::error_code ignored;
    fs::remove(network_svg, ignored);   // no stale picture of an earlier network
  }

  PictureCaption caption = EpisodeCaption(scenario, episode, StageName(run.stage) + "/best.textproto", episode_seed);
  WriteFieldPicture(run.dir + "/episode.png", episode.trails, caption, sim::sensing::KeeperLineX(PlatformOf(scenario)));

  WriteFileAtomically(run.dir + "/heldout.json", JsonText(heldout));
  WriteFileAtomically(run.dir + "/report.md",
                      Report(run, heldout, controllers, *network, network_note, episode.evaluation, episode.drawn));
  return heldout;
}

}  // namespace cgnp::report
