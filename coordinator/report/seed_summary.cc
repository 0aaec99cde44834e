#include "report/seed_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cgnp::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json SpreadJson(const Spread& s) {
  return {{"n", s.n}, {"mean", Number(s.mean)}, {"sd", Number(s.sd)}, {"best", Number(s.best)}};
}

nlohmann::json PairedJson(const PairedComparison& p) {
  return {{"n", p.n}, {"mean", Number(p.mean)}, {"paired_se", Number(p.se)}, {"beats", p.beats}};
}

}  // namespace

Spread SpreadOf(const std::vector<double>& values) {
  Spread s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) return {0, kNaN, kNaN, kNaN};
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / s.n;
  s.best = *std::max_element(values.begin(), values.end());
  if (s.n < 2) {
    s.sd = kNaN;
  } else {
    double squares = 0;
    for (double v : values) squares += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(squares / (s.n - 1));
  }
  return s;
}

PairedComparison PairedOf(const std::vector<double>& final_values, const std::vector<double>& other) {
  if (final_values.size() != other.size()) throw std::invalid_argument("PairedOf: unpaired values");
  std::vector<double> differences;
  for (size_t i = 0; i < final_values.size(); ++i) differences.push_back(final_values[i] - other[i]);
  const Spread d = SpreadOf(differences);
  PairedComparison p;
  p.n = d.n;
  p.mean = d.mean;
  p.se = d.n < 2 ? kNaN : d.sd / std::sqrt(d.n);
  p.beats = std::isfinite(p.se) && p.mean > p.se;
  return p;
}

SeedSummary SummarizeSeeds(std::vector<SeedFigures> seeds, std::optional<double> template_value) {
  SeedSummary s;
  s.seeds = std::move(seeds);
  s.template_value = template_value;
  std::vector<double> gen0, ga, trained, trained_with_gen0;
  for (const SeedFigures& f : s.seeds) {
    trained.push_back(f.trained);
    if (f.ga_best) ga.push_back(*f.ga_best);
    if (f.gen0_best) {
      gen0.push_back(*f.gen0_best);
      trained_with_gen0.push_back(f.trained);
    }
  }
  s.gen0_best = SpreadOf(gen0);
  s.ga_best = SpreadOf(ga);
  s.trained = SpreadOf(trained);
  s.final_minus_gen0_best = PairedOf(trained_with_gen0, gen0);
  s.final_minus_template =
      template_value ? PairedOf(trained, std::vector<double>(trained.size(), *template_value)) : PairedOf({}, {});
  return s;
}

nlohmann::json SeedSummaryJson(const SeedSummary& summary) {
  return {{"gen0_best", SpreadJson(summary.gen0_best)},
          {"ga_best", SpreadJson(summary.ga_best)},
          {"trained", SpreadJson(summary.trained)},
          {"final_minus_gen0_best", PairedJson(summary.final_minus_gen0_best)},
          {"final_minus_template", PairedJson(summary.final_minus_template)}};
}

}  // namespace cgnp::report
