// The simple GA (coordinator/optimizer/simple_ga.h): the first population, seeding,
// breeding's determinism and elitism; and the registries it is looked up in.
#include "optimizer/simple_ga.h"

#include <gtest/gtest.h>

#include <set>

#include "util/input_error.h"

namespace cgnp {
namespace {

std::vector<GeneInfo> ThreeGenes() {
  return {GeneInfo{"a", AlleleSet::Integers(0, 9)}, GeneInfo{"b", AlleleSet::Integers(0, 99)},
          GeneInfo{"c", AlleleSet::Integers(-5, 5)}};
}

// The thesis's settings (pCrossover 0.6, pMutation 0.08, elitism) with `population`.
GaParameters Thesis(int population) { return GaParameters{population, 0.6, 0.08, true}; }

SimpleGa Ga(int population) { return SimpleGa(ThreeGenes(), Thesis(population)); }

std::vector<Individual> WithFitness(const std::vector<Genome>& genomes) {
  std::vector<Individual> out;
  for (const Genome& g : genomes) out.push_back({g, g[0] + g[1] / 100.0});
  return out;
}

TEST(SimpleGaTest, TheFirstPopulationDrawsEveryGeneFromItsAlleleSet) {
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

TEST(SimpleGaTest, SeedsReplaceTheFirstIndividualsAndLeaveTheOthersAsUnseeded) {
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

TEST(SimpleGaTest, BreedingDependsOnlyOnThePopulationAndTheRandomState) {
  Random init(3);
  SimpleGa ga = Ga(20);
  const std::vector<Individual> population = WithFitness(ga.InitialPopulation(init));
  Random first(11), second(11), other(12);
  EXPECT_EQ(ga.Breed(population, first), ga.Breed(population, second));
  EXPECT_NE(ga.Breed(population, first), ga.Breed(population, other));
}

TEST(SimpleGaTest, ElitismKeepsThePreviousBestInPlaceOfTheNewWorst) {
  SimpleGa ga = Ga(3);
  Random unused(1);
  const std::vector<Individual> previous = {{{9, 99, 0}, 9.99}, {{0, 0, 0}, 0}, {{1, 0, 0}, 1}};
  const std::vector<Individual> next =
      ga.Survivors(previous, {{{2, 0, 0}, 2}, {{0, 50, 0}, 0.5}, {{3, 0, 0}, 3}}, unused);
  EXPECT_EQ(next[1].genome, (Genome{9, 99, 0}));
  EXPECT_EQ(next[1].fitness, 9.99);
  EXPECT_EQ(next[0].fitness, 2);
  EXPECT_EQ(next[2].fitness, 3);
}

TEST(SimpleGaTest, WithoutElitismTheOffspringAreTheNextPopulation) {
  GaParameters p = Thesis(120);
  p.elitism = false;
  SimpleGa ga(ThreeGenes(), p);
  Random unused(1);
  const std::vector<Individual> previous = {{{9, 99, 0}, 9.99}};
  const std::vector<Individual> next = ga.Survivors(previous, {{{2, 0, 0}, 2}, {{0, 50, 0}, 0.5}}, unused);
  EXPECT_EQ(next[0].fitness, 2);
  EXPECT_EQ(next[1].fitness, 0.5);
}

TEST(SimpleGaTest, AnOddPopulationBreedsAsManyChildren) {
  Random init(3), random(5);
  SimpleGa ga = Ga(7);
  const std::vector<Genome> children = ga.Breed(WithFitness(ga.InitialPopulation(init)), random);
  ASSERT_EQ(children.size(), 7u);
  for (const Genome& g : children) EXPECT_EQ(g.size(), 3u);
}

TEST(SimpleGaTest, IsStatelessSoItsCheckpointFieldStaysEmpty) {
  Random init(3), random(5);
  SimpleGa ga = Ga(6);
  ga.Breed(WithFitness(ga.InitialPopulation(init)), random);
  EXPECT_EQ(ga.SaveState(), "");
}

TEST(OptimizerRegistryTest, AnEmptyNameIsTheSimpleGaAndUnknownNamesAreRefused) {
  ASSERT_NE(FindOptimizerType(""), nullptr);
  EXPECT_EQ(FindOptimizerType("")->name, "simple_ga");
  EXPECT_EQ(FindOptimizerType("simple_ga"), FindOptimizerType(""));
  EXPECT_EQ(FindOptimizerType("annealing"), nullptr);
  pb::GaSettings settings;
  settings.set_population(4);
  EXPECT_NE(MakeOptimizer(ThreeGenes(), settings), nullptr);
  settings.set_optimizer("annealing");
  EXPECT_THROW(MakeOptimizer(ThreeGenes(), settings), InputError);
}

TEST(OperatorRegistryTest, FindsTheSimpleGasOperatorsByNameAndRefusesOthers) {
  EXPECT_NO_THROW(FindScaling("linear"));
  EXPECT_NO_THROW(FindSelection("roulette_wheel"));
  EXPECT_NO_THROW(FindCrossover("uniform"));
  EXPECT_NO_THROW(FindMutation("flip"));
  EXPECT_NO_THROW(FindElitism("replace_worst"));
  EXPECT_NO_THROW(FindElitism("none"));
  EXPECT_THROW(FindSelection("stochastic_universal"), InputError);   // "tournament" is one now
}

// Made from the registry, the simple GA breeds exactly what it does made by hand: the
// trainer's path and the unit tests' are one.
TEST(OptimizerRegistryTest, TheRegistrysSimpleGaIsTheSimpleGa) {
  pb::GaSettings settings;
  settings.set_population(9);
  settings.set_p_crossover(0.6);
  settings.set_p_mutation(0.08);
  settings.set_elitism(true);
  const std::unique_ptr<Optimizer> made = MakeOptimizer(ThreeGenes(), settings);
  SimpleGa direct = Ga(9);
  Random a(4), b(4);
  const std::vector<Genome> first = made->InitialPopulation(a, {});
  EXPECT_EQ(first, direct.InitialPopulation(b));
  EXPECT_EQ(made->Breed(WithFitness(first), a), direct.Breed(WithFitness(first), b));
}

}  // namespace
}  // namespace cgnp
