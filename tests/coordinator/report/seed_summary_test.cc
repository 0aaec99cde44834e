// Unit tests of the aggregation over training seeds (coordinator/report/seed_summary.h):
// mean, sample standard deviation, best, the paired standard error and its verdict, worked
// by hand.
#include "report/seed_summary.h"

#include <cmath>

#include <gtest/gtest.h>

namespace {

using cgnp::report::PairedOf;
using cgnp::report::SeedFigures;
using cgnp::report::SpreadOf;
using cgnp::report::SeedSummaryJson;
using cgnp::report::SummarizeSeeds;

TEST(SeedSummaryTest, SpreadIsMeanSampleSdAndBest) {
  // 0.90, 0.94, 0.98: mean 0.94, deviations -0.04, 0, 0.04, sum of squares 0.0032 over n-1 = 2.
  const auto s = SpreadOf({0.90, 0.94, 0.98});
  EXPECT_EQ(s.n, 3);
  EXPECT_NEAR(s.mean, 0.94, 1e-12);
  EXPECT_NEAR(s.sd, std::sqrt(0.0016), 1e-12);
  EXPECT_DOUBLE_EQ(s.best, 0.98);
}

TEST(SeedSummaryTest, OneValueHasNoSdAndNoneHasNothing) {
  const auto one = SpreadOf({0.5});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.mean, 0.5);
  EXPECT_TRUE(std::isnan(one.sd));
  const auto none = SpreadOf({});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean));
}

TEST(SeedSummaryTest, PairedStandardErrorIsTheSdOfTheDifferencesOverRootN) {
  // Differences 0.02, 0.04, 0.06, 0.08: mean 0.05, sample sd sqrt(0.002/3), se sd/2.
  const auto p = PairedOf({0.92, 0.94, 0.96, 0.98}, {0.90, 0.90, 0.90, 0.90});
  EXPECT_EQ(p.n, 4);
  EXPECT_NEAR(p.mean, 0.05, 1e-12);
  EXPECT_NEAR(p.se, std::sqrt(0.002 / 3) / 2, 1e-12);
  EXPECT_TRUE(p.beats);   // 0.05 > 0.0129
}

TEST(SeedSummaryTest, AMeanWithinOneStandardErrorDoesNotBeat) {
  // Differences +0.10 and -0.06: mean 0.02, sd sqrt(0.0128), se 0.08.
  const auto p = PairedOf({1.10, 0.94}, {1.0, 1.0});
  EXPECT_NEAR(p.mean, 0.02, 1e-12);
  EXPECT_NEAR(p.se, 0.08, 1e-12);
  EXPECT_FALSE(p.beats);
  // A loss never beats; one seed has no standard error, so no verdict of yes.
  EXPECT_FALSE(PairedOf({0.8, 0.7}, {0.9, 0.9}).beats);
  EXPECT_FALSE(PairedOf({1.0}, {0.0}).beats);
  EXPECT_THROW(PairedOf({1.0}, {}), std::invalid_argument);
}

TEST(SeedSummaryTest, SummaryPairsFinalWithGen0AndTheTemplateAndSkipsMissingFigures) {
  std::vector<SeedFigures> seeds = {{1, 0.2, 0.80, 0.85, 0.90}, {2, 0.3, 0.70, 0.86, 0.94}, {3, 0.1, std::nullopt, std::nullopt, 0.98}};
  const auto s = SummarizeSeeds(seeds, 0.88);
  EXPECT_EQ(s.trained.n, 3);
  EXPECT_NEAR(s.trained.mean, 0.94, 1e-12);
  EXPECT_EQ(s.gen0_best.n, 2);
  EXPECT_NEAR(s.gen0_best.mean, 0.75, 1e-12);
  EXPECT_EQ(s.ga_best.n, 2);
  EXPECT_DOUBLE_EQ(s.ga_best.best, 0.86);
  // final - gen-0 over seeds 1 and 2: 0.10 and 0.24.
  EXPECT_EQ(s.final_minus_gen0_best.n, 2);
  EXPECT_NEAR(s.final_minus_gen0_best.mean, 0.17, 1e-12);
  EXPECT_NEAR(s.final_minus_gen0_best.se, SpreadOf({0.10, 0.24}).sd / std::sqrt(2), 1e-12);
  // final - template over all three: 0.02, 0.06, 0.10; se is the trained sd / sqrt(3).
  EXPECT_EQ(s.final_minus_template.n, 3);
  EXPECT_NEAR(s.final_minus_template.mean, 0.06, 1e-12);
  EXPECT_NEAR(s.final_minus_template.se, s.trained.sd / std::sqrt(3), 1e-12);
  EXPECT_TRUE(s.final_minus_template.beats);

  const nlohmann::json j = SeedSummaryJson(s);
  EXPECT_NEAR(j["trained"]["sd"].get<double>(), s.trained.sd, 1e-15);
  EXPECT_EQ(j["final_minus_template"]["beats"], true);
  EXPECT_NEAR(j["final_minus_gen0_best"]["paired_se"].get<double>(), s.final_minus_gen0_best.se, 1e-15);
  EXPECT_TRUE(SeedSummaryJson(SummarizeSeeds({{1, 0, 0.5, 0.5, 0.6}}, std::nullopt))["trained"]["sd"].is_null());
}

}  // namespace
