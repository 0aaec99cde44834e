// SeedOverlay: several seeds' curves on one chart, with their spread per generation.
#include "dashboard/seed_overlay.h"

#include <cmath>

#include <gtest/gtest.h>

namespace cgnp {
namespace {

using nlohmann::json;

TEST(SeedOverlayTest, TheSpreadIsOverTheSeedsThatReachedEachGeneration) {
  const json overlay = SeedOverlay({{"dds/a", "a", {{0, 1.0}, {1, 2.0}, {2, 4.0}}},
                                    {"dds/b", "b", {{0, 3.0}, {1, 4.0}}},
                                    {"dds/c", "c", {{0, 2.0}, {1, 3.0}}}});
  ASSERT_EQ(overlay["seeds"].size(), 3u);
  EXPECT_EQ(overlay["seeds"][0]["curve"][2], (json{2, 4.0}));
  const json& spread = overlay["spread"];
  ASSERT_EQ(spread.size(), 3u);
  EXPECT_EQ(spread[0], (json{{"generation", 0}, {"n", 3}, {"mean", 2.0}, {"sd", 1.0}, {"min", 1.0}, {"max", 3.0}}));
  EXPECT_EQ(spread[1]["mean"], 3.0);
  EXPECT_EQ(spread[2]["n"], 1) << "only one seed got there";
  EXPECT_TRUE(spread[2]["sd"].is_null()) << "no sd of one value";
  EXPECT_EQ(spread[2]["max"], 4.0);
}

TEST(SeedOverlayTest, ARunAloneHasNoOverlay) {
  EXPECT_TRUE(SeedOverlay({}).is_null());
  EXPECT_TRUE(SeedOverlay({{"dds/a", "a", {{0, 1.0}}}}).is_null());
}

TEST(SeedOverlayTest, SeedsWithoutGenerationsYetGiveAnEmptySpread) {
  const json overlay = SeedOverlay({{"dds/a", "a", {}}, {"dds/b", "b", {}}});
  EXPECT_EQ(overlay["seeds"].size(), 2u);
  EXPECT_TRUE(overlay["spread"].empty());
}

}  // namespace
}  // namespace cgnp
