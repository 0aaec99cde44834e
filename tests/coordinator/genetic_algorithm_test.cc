// The genetic algorithm (coordinator/genetic_algorithm.h): the first population, seeding,
// breeding's determinism and elitism.
#include "genetic_algorithm.h"

#include <gtest/gtest.h>

#include <set>

namespace cgnp {
namespace {

std::vector<GeneInfo> ThreeGenes() {
  return {GeneInfo{"a", AlleleSet::Integers(0, 9)}, GeneInfo{"b", AlleleSet::Integers(0, 99)},
          GeneInfo{"c", AlleleSet::Integers(-5, 5)}};
}

GeneticAlgorithm Ga(int population) {
  GaParameters p;
  p.population = population;
  return GeneticAlgorithm(ThreeGenes(), p);
}

std::vector<Individual> WithFitness(const std::vector<Genome>& genomes) {
  std::vector<Individual> out;
  for (const Genome& g : genomes) out.push_back({g, g[0] + g[1] / 100.0});
  return out;
}

TEST(GeneticAlgorithmTest, TheFirstPopulationDrawsEveryGeneFromItsAlleleSet) {
  Random random(7);
  const std::vector<Genome> population = Ga(50).InitialPopulation(random);
  ASSERT_EQ(population.size(), 50u);
  std::set<double> a_values;
  for (const Genome& g : population) {
    ASSERT_EQ(g.size(), 3u);
    EXPECT_TRUE(g[0] >= 0 && g[0] <= 9 && g[1] >= 0 && g[1] <= 99 && g[2] >= -5 && g[2] <= 5);
    a_values.insert(g[0]);
  }
  EXPECT_GT(a_values.size(), 5u);  // drawn, not one value
}

TEST(GeneticAlgorithmTest, SeedsReplaceTheFirstIndividualsAndLeaveTheOthersAsUnseeded) {
  Random plain_random(7), seeded_random(7);
  const std::vector<Genome> plain = Ga(10).InitialPopulation(plain_random);
  const Genome seed{4, 44, -4};
  const std::vector<Genome> seeded = Ga(10).InitialPopulation(seeded_random, {seed});
  ASSERT_EQ(seeded.size(), 10u);
  EXPECT_EQ(seeded[0], seed);
  EXPECT_NE(plain[0], seed);
  for (size_t i = 1; i < seeded.size(); ++i) EXPECT_EQ(seeded[i], plain[i]) << i;
  EXPECT_EQ(seeded_random.state(), plain_random.state());  // the stream goes on as unseeded
}

TEST(GeneticAlgorithmTest, BreedingDependsOnlyOnThePopulationAndTheRandomState) {
  Random init(3);
  const GeneticAlgorithm ga = Ga(20);
  const std::vector<Individual> population = WithFitness(ga.InitialPopulation(init));
  Random first(11), second(11), other(12);
  EXPECT_EQ(ga.Breed(population, first), ga.Breed(population, second));
  EXPECT_NE(ga.Breed(population, first), ga.Breed(population, other));
}

TEST(GeneticAlgorithmTest, ElitismKeepsThePreviousBestInPlaceOfTheNewWorst) {
  const GeneticAlgorithm ga = Ga(3);
  const std::vector<Individual> previous = {{{9, 99, 0}, 9.99}, {{0, 0, 0}, 0}, {{1, 0, 0}, 1}};
  std::vector<Individual> next = {{{2, 0, 0}, 2}, {{0, 50, 0}, 0.5}, {{3, 0, 0}, 3}};
  ga.KeepElite(previous, next);
  EXPECT_EQ(next[1].genome, (Genome{9, 99, 0}));
  EXPECT_EQ(next[1].fitness, 9.99);
  EXPECT_EQ(next[0].fitness, 2);
  EXPECT_EQ(next[2].fitness, 3);
}

}  // namespace
}  // namespace cgnp
