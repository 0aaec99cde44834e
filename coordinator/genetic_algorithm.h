#ifndef CGNP_COORDINATOR_GENETIC_ALGORITHM_H_
#define CGNP_COORDINATOR_GENETIC_ALGORITHM_H_

#include <vector>

#include "cgnp/genome.h"
#include "util/random.h"

namespace cgnp {

struct Individual {
  Genome genome;
  double fitness = 0;
};

struct GaParameters {
  int population = 120;
  double p_crossover = 0.6;
  double p_mutation = 0.08;
  bool elitism = true;
};

// The genetic algorithm of GAlib's GASimpleGA with GARealGenome, as the thesis used it
// (Sections 2.2, 6.2.3), maximising:
//   - the first population draws every gene uniformly from its allele set (then, beyond
//     GAlib, its first individuals may be replaced by given seed genomes);
//   - each generation selects parents by roulette wheel on linearly scaled fitness
//     (GALinearScaling, multiplier 1.2; the wheel over the population sorted best first);
//   - per pair of parents, with probability p_crossover, uniform crossover gives two
//     children taking each gene from either parent with probability 1/2; otherwise copies;
//   - mutation re-draws a gene from its allele set: when p_mutation x length < 1 each gene
//     with probability p_mutation, otherwise that many genes (rounded up) chosen at random;
//   - with elitism, once the new population is evaluated, the previous best replaces the
//     new worst if the previous best was better.
// Every random choice comes from the Random passed in, in a fixed order.
class GeneticAlgorithm {
 public:
  GeneticAlgorithm(std::vector<GeneInfo> genes, GaParameters parameters);

  // The genomes of the first population: all drawn at random, then the first
  // `seeds.size()` replaced by `seeds` (so the other individuals are those of an unseeded
  // run). Each seed must be a genome of these genes.
  std::vector<Genome> InitialPopulation(Random& random, const std::vector<Genome>& seeds = {}) const;

  // The genomes of the next generation, bred from `population` (evaluated).
  std::vector<Genome> Breed(const std::vector<Individual>& population, Random& random) const;

  // Applies elitism: `next` (evaluated) keeps the previous best in place of its worst when
  // the previous best was better.
  void KeepElite(const std::vector<Individual>& previous, std::vector<Individual>& next) const;

  // GALinearScaling of raw fitness values (multiplier 1.2, negative results clipped to 0).
  static std::vector<double> LinearScaling(const std::vector<double>& fitness);

 private:
  double RandomAllele(size_t gene, Random& random) const;
  void Mutate(Genome& genome, Random& random) const;

  std::vector<GeneInfo> genes_;
  GaParameters parameters_;
};

// Indices of `population` sorted by fitness, best first; ties keep the population order.
std::vector<size_t> RankByFitness(const std::vector<Individual>& population);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_GENETIC_ALGORITHM_H_
