#ifndef CGNP_COORDINATOR_REPORT_SEED_SUMMARY_H_
#define CGNP_COORDINATOR_REPORT_SEED_SUMMARY_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cgnp::report {

// The aggregation of a stage trained with several GA seeds (`train --seeds N`, seeds.json):
// one held-out figure (the stage's main one, MainFigureOf) per seed and network of the ladder,
// all measured on the same held-out shots, summed up as
// - a Spread per network: n, mean, sample standard deviation (n - 1 in the denominator; NaN
//   when n < 2) and best (the maximum: every main figure is better higher);
// - a PairedComparison of the final network against gen-0 best and against the template:
//   per seed d_i = final_i - other_i, then mean(d), the paired standard error
//   sd(d) / sqrt(n) (NaN when n < 2), and `beats`: mean(d) > se, false when se is NaN.
// A seed without a figure (a folder written before gen0_best/ga_best existed) is left out of
// that network's Spread and of the comparisons that need it. Pure functions: no files.

struct Spread {
  int n = 0;
  double mean = 0, sd = 0, best = 0;
};
Spread SpreadOf(const std::vector<double>& values);

struct PairedComparison {
  int n = 0;
  double mean = 0, se = 0;
  bool beats = false;
};
// `final_values` and `other` pair by index; they must be as long as each other.
PairedComparison PairedOf(const std::vector<double>& final_values, const std::vector<double>& other);

// One seed's figures: its training fitness (seeds.json's best_fitness) and held-out figures.
struct SeedFigures {
  std::uint64_t seed = 0;
  double training_fitness = 0;
  std::optional<double> gen0_best, ga_best;
  double trained = 0;
};

struct SeedSummary {
  std::vector<SeedFigures> seeds;
  std::optional<double> template_value;   // one template for every seed: only the GA seed varies
  Spread gen0_best, ga_best, trained;
  PairedComparison final_minus_gen0_best, final_minus_template;
};
SeedSummary SummarizeSeeds(std::vector<SeedFigures> seeds, std::optional<double> template_value);

// {"gen0_best"|"ga_best"|"trained": {"n", "mean", "sd", "best"},
//  "final_minus_gen0_best"|"final_minus_template": {"n", "mean", "paired_se", "beats"}};
// NaN is written as null.
nlohmann::json SeedSummaryJson(const SeedSummary& summary);

}  // namespace cgnp::report

#endif  // CGNP_COORDINATOR_REPORT_SEED_SUMMARY_H_
