// The held-out ladder of a stage report, through real processes: two tiny Goal Defending
// trainings (GA seeds 4 and 5, --in-process) are put together as `train --seeds 2` lays out a
// stage folder (seed_<S>/ run folders, seeds.json, the chosen seed's files copied up; the
// test writes seeds.json and the copies itself), `report --stage-dir` runs on it, and
// heldout.json and report.md are read back: the ladder (template, gen-0 best, GA best,
// final), the table's order, "what training added", and the "seeds" figures recomputed from
// the per-seed held-out results.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command_runner.h"

namespace {

namespace fs = std::filesystem;

using cgnp::testing::ReadAll;
using cgnp::testing::Result;
using cgnp::testing::Source;
using cgnp::testing::Succeeded;
using cgnp::testing::TempDir;
using cgnp::testing::WriteAll;

// The mean and sample sd of `v`.
std::pair<double, double> MeanSd(const std::vector<double>& v) {
  double sum = 0, squares = 0;
  for (double x : v) sum += x;
  const double mean = sum / v.size();
  for (double x : v) squares += (x - mean) * (x - mean);
  return {mean, std::sqrt(squares / (v.size() - 1))};
}

// The stage folder `train --seeds` writes for GA seeds seeds.front().. (consecutive).
fs::path TrainSeeds(const fs::path& root, const std::vector<int>& seeds) {
  const fs::path stage = root / "defending";
  const Result run = cgnp::testing::RunCommand(
      CGNP_COORDINATOR_BIN,
      {"train", "--in-process", "--threads", "2", "--config", Source("configs/stages/defending.textproto"), "--preset",
       "tiny", "--seed", std::to_string(seeds.front()), "--seeds", std::to_string(seeds.size()), "--out",
       stage.string()},
      root);
  EXPECT_EQ(run.status, 0) << run.err;
  return stage;
}

TEST(LadderReportTest, TwoSeedsReportTheLadderInOrderWhatTrainingAddedAndTheSeedFigures) {
  TempDir tmp;
  const fs::path stage = TrainSeeds(tmp.path(), {4, 5});
  for (const char* name : {"gen0_best.textproto", "ga_best.textproto", "best.textproto"})
    ASSERT_TRUE(fs::is_regular_file(stage / "seed_4" / name)) << name << ": the trainer writes it";
  const Result report = cgnp::testing::RunCommand(CGNP_COORDINATOR_BIN, {"report", "--stage-dir", stage.string()}, tmp.path());
  ASSERT_TRUE(Succeeded(report));

  // heldout.json: the ladder and the references, one entry per key, on the same 1000 shots.
  const nlohmann::json h = nlohmann::json::parse(ReadAll(stage / "heldout.json"));
  for (const char* key : {"template", "gen0_best", "ga_best", "trained", "pong_keeper", "still_keeper", "appendix_c_defending"}) {
    ASSERT_TRUE(h.contains(key)) << key;
    EXPECT_EQ(h.at(key).at("shots"), 1000) << key;
  }

  // report.md: the table's rows in ladder order, then references, thesis networks, thesis's own figures.
  const std::string md = ReadAll(stage / "report.md");
  std::vector<size_t> at;
  for (const char* row : {"| template as written (goal_defending.textproto) |", "| best of generation 0 (gen0_best.textproto) |",
                          "| GA best, before hill climbing (ga_best.textproto) |", "| final: trained (best.textproto) |",
                          "| hand-written Pong keeper", "| keeper that never moves", "| thesis's network, in our world: Appendix C",
                          "| **thesis, in its own world** (Section 7.3)"}) {
    at.push_back(md.find(row));
    ASSERT_NE(at.back(), std::string::npos) << row << "\n" << md;
    if (at.size() > 1) {
      EXPECT_LT(at[at.size() - 2], at.back()) << row << " out of order";
    }
  }

  // What training added: final - template in percentage points, as heldout.json gives it.
  const double d = h["trained"]["save_rate"].get<double>() - h["template"]["save_rate"].get<double>();
  char added[64];
  std::snprintf(added, sizeof added, "template as written %s%.1f pp", d < -0.0005 ? "\u2212" : "+", std::fabs(d) * 100);
  EXPECT_NE(md.find("**What training added**"), std::string::npos);
  EXPECT_NE(md.find(added), std::string::npos) << added << "\n" << md;

  // heldout.json's "seeds": what the per-seed held-out figures give.
  const nlohmann::json& s = h.at("seeds");
  ASSERT_EQ(s.at("runs").size(), 2u);
  EXPECT_EQ(s.at("metric"), "save_rate");
  std::vector<double> gen0, ga, trained, minus_gen0, minus_template;
  for (const nlohmann::json& run : s.at("runs")) {
    gen0.push_back(run.at("gen0_best").at("save_rate").get<double>());
    ga.push_back(run.at("ga_best").at("save_rate").get<double>());
    trained.push_back(run.at("trained").at("save_rate").get<double>());
    minus_gen0.push_back(trained.back() - gen0.back());
    minus_template.push_back(trained.back() - h["template"]["save_rate"].get<double>());
  }
  for (const auto& [key, values] : {std::pair{"gen0_best", gen0}, std::pair{"ga_best", ga}, std::pair{"trained", trained}}) {
    const auto [mean, sd] = MeanSd(values);
    EXPECT_NEAR(s.at(key).at("mean").get<double>(), mean, 1e-12) << key;
    EXPECT_NEAR(s.at(key).at("sd").get<double>(), sd, 1e-12) << key;
    EXPECT_DOUBLE_EQ(s.at(key).at("best").get<double>(), std::max(values[0], values[1])) << key;
  }
  // The chosen seed's trained figure is the stage's own.
  EXPECT_DOUBLE_EQ(s.at("runs")[s.at("chosen_seed").get<int>() == 4 ? 0 : 1].at("trained").at("save_rate").get<double>(),
                   h["trained"]["save_rate"].get<double>());
  for (const auto& [key, values] : {std::pair{"final_minus_gen0_best", minus_gen0}, std::pair{"final_minus_template", minus_template}}) {
    const auto [mean, sd] = MeanSd(values);
    const double se = sd / std::sqrt(2.0);
    EXPECT_NEAR(s.at(key).at("mean").get<double>(), mean, 1e-12) << key;
    EXPECT_NEAR(s.at(key).at("paired_se").get<double>(), se, 1e-12) << key;
    EXPECT_EQ(s.at(key).at("beats").get<bool>(), mean > se) << key;
  }
  EXPECT_NE(md.find("## Across 2 training seeds"), std::string::npos) << md;
  EXPECT_NE(md.find("| final \u2212 gen-0 best (save rate) |"), std::string::npos);
  // Goal stages are judged on the fitness too: the same aggregation under by_metric.
  const nlohmann::json& fitness = s.at("by_metric").at("fitness");
  EXPECT_EQ(fitness.at("final_minus_template").at("n"), 2);
  EXPECT_NE(md.find("| final \u2212 template as written (fitness) |"), std::string::npos);
  // The fitness plot draws each seed's maximum.
  const std::string svg = ReadAll(stage / "fitness.svg");
  size_t curves = 0;
  for (size_t i = svg.find("class=\"seed-max\""); i != std::string::npos; i = svg.find("class=\"seed-max\"", i + 1)) ++curves;
  EXPECT_EQ(curves, 2u);
}

}  // namespace
