// Hill climbing (coordinator/hill_climbing.h): which neighbours a genome has and in what
// order, which individuals climb, and when a climber moves.
#include "hill_climbing.h"

#include <gtest/gtest.h>

namespace cgnp {
namespace {

// A small set (4 values: every other value is a neighbour) and a grid of 250 values
// (steps of 1, 10 and 100).
std::vector<GeneInfo> Genes() {
  return {GeneInfo{"small", AlleleSet::Enumerated({0, 1, 2, 3})}, GeneInfo{"grid", AlleleSet::Integers(0, 249)}};
}

TEST(HillClimbingTest, ASmallSetGeneStepsToEachOtherValueAGridGeneByPowersOfTen) {
  const std::vector<Genome> n = Neighbours({2, 120}, Genes());
  const std::vector<Genome> expected = {
      {0, 120}, {1, 120}, {3, 120},                       // gene 0: every other value, in order
      {2, 119}, {2, 121}, {2, 110}, {2, 130}, {2, 20}, {2, 220},   // gene 1: smaller first, down first
  };
  EXPECT_EQ(n, expected);
}

TEST(HillClimbingTest, GridStepsStopAtTheGridsEnds) {
  const std::vector<Genome> n = Neighbours({0, 5}, Genes());
  const std::vector<Genome> expected = {{1, 5}, {2, 5}, {3, 5}, {0, 4}, {0, 6}, {0, 15}, {0, 105}};
  EXPECT_EQ(n, expected);
}

TEST(HillClimbingTest, AGeneOffItsGridHasNoNeighbours) {
  // 2.5 is not in the small set (an imported value): only the grid gene moves.
  const std::vector<Genome> n = Neighbours({2.5, 249}, Genes());
  const std::vector<Genome> expected = {{2.5, 248}, {2.5, 239}, {2.5, 149}};
  EXPECT_EQ(n, expected);
}

TEST(HillClimbingTest, ClimbersAreTheBestDistinctGenomesBestFirst) {
  const std::vector<Individual> population = {
      {{0, 1}, 1.0}, {{0, 9}, 9.0}, {{0, 9}, 9.0}, {{0, 5}, 5.0}, {{0, 7}, 7.0}};
  const std::vector<Individual> climbers = Climbers(population, 3);
  ASSERT_EQ(climbers.size(), 3u);
  EXPECT_EQ(climbers[0].genome, (Genome{0, 9}));   // once, though twice in the population
  EXPECT_EQ(climbers[1].genome, (Genome{0, 7}));
  EXPECT_EQ(climbers[2].genome, (Genome{0, 5}));
  EXPECT_EQ(Climbers(population, 10).size(), 4u);   // no more than there are distinct genomes
}

TEST(HillClimbingTest, AClimberMovesToItsBestStrictlyBetterNeighbourTheFirstOfEqualOnes) {
  std::vector<Individual> climbers = {{{0, 0}, 1.0}, {{1, 1}, 5.0}};
  const std::vector<std::vector<Genome>> neighbours = {{{0, 1}, {0, 2}, {0, 3}}, {{1, 2}, {1, 3}}};
  const std::vector<std::vector<double>> fitness = {{2.0, 3.0, 3.0}, {5.0, 4.0}};
  EXPECT_TRUE(ClimbOneRound(climbers, neighbours, fitness));
  EXPECT_EQ(climbers[0].genome, (Genome{0, 2}));   // 3.0, the first of the two
  EXPECT_EQ(climbers[0].fitness, 3.0);
  EXPECT_EQ(climbers[1].genome, (Genome{1, 1}));   // an equal neighbour is no move
  EXPECT_EQ(climbers[1].fitness, 5.0);
}

TEST(HillClimbingTest, ARoundWithoutAStrictlyBetterNeighbourIsALocalMaximum) {
  std::vector<Individual> climbers = {{{0, 0}, 1.0}};
  EXPECT_FALSE(ClimbOneRound(climbers, {{{0, 1}, {0, 2}}}, {{1.0, 0.5}}));
  EXPECT_EQ(climbers[0].genome, (Genome{0, 0}));
  std::vector<Individual> lonely = {{{0, 0}, 1.0}};
  EXPECT_FALSE(ClimbOneRound(lonely, {{}}, {{}}));   // no neighbours at all
}

// pb::Confirmation: better neighbours tried best first (the first of equal ones first), at
// most `tries`, the climber moving to the first confirmed; none confirmed, it stays.
TEST(HillClimbingTest, AConfirmedRoundMovesToTheBestNeighbourTheConfirmationAccepts) {
  std::vector<Individual> climbers = {{{0, 0}, 1.0}, {{1, 1}, 5.0}};
  const std::vector<std::vector<Genome>> neighbours = {{{0, 1}, {0, 2}, {0, 3}, {0, 4}}, {{1, 2}, {1, 3}}};
  const std::vector<std::vector<double>> fitness = {{2.0, 4.0, 3.0, 4.0}, {6.0, 7.0}};
  std::vector<Genome> asked;
  auto confirms = [&](const Genome& from, const Genome& to) {
    asked.push_back(to);
    EXPECT_TRUE(from == (Genome{0, 0}) || from == (Genome{1, 1}));
    return to == (Genome{0, 3}) || to == (Genome{1, 2});   // the third best of climber 0, the second of 1
  };
  EXPECT_TRUE(ClimbOneRoundConfirmed(climbers, neighbours, fitness, 3, confirms));
  EXPECT_EQ(asked, (std::vector<Genome>{{0, 2}, {0, 4}, {0, 3}, {1, 3}, {1, 2}}));
  EXPECT_EQ(climbers[0].genome, (Genome{0, 3}));
  EXPECT_EQ(climbers[0].fitness, 3.0) << "the climber keeps its training fitness";
  EXPECT_EQ(climbers[1].genome, (Genome{1, 2}));
}

TEST(HillClimbingTest, AConfirmedRoundTriesAtMostItsTriesAndStaysWhenNoneIsConfirmed) {
  std::vector<Individual> climbers = {{{0, 0}, 1.0}};
  int asked = 0;
  auto never = [&](const Genome&, const Genome&) { return ++asked, false; };
  EXPECT_FALSE(ClimbOneRoundConfirmed(climbers, {{{0, 1}, {0, 2}, {0, 3}}}, {{2.0, 3.0, 4.0}}, 2, never));
  EXPECT_EQ(asked, 2);
  EXPECT_EQ(climbers[0].genome, (Genome{0, 0}));
  auto always = [&](const Genome&, const Genome&) { return ++asked, true; };
  EXPECT_FALSE(ClimbOneRoundConfirmed(climbers, {{{0, 1}}}, {{0.5}}, 3, always)) << "no better neighbour: not asked";
  EXPECT_EQ(asked, 2);
}

}  // namespace
}  // namespace cgnp
