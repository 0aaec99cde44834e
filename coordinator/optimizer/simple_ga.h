#ifndef CGNP_COORDINATOR_OPTIMIZER_SIMPLE_GA_H_
#define CGNP_COORDINATOR_OPTIMIZER_SIMPLE_GA_H_

#include <memory>
#include <vector>

#include "optimizer/operators.h"
#include "optimizer/optimizer.h"

namespace cgnp {

// A SimpleGa's settings, all to be given: their defaults live in the config resolution
// (training_config.cc's ResolveGa), which fills the GaSettings they are taken from.
struct GaParameters {
  int population = 0;
  double p_crossover = 0;
  double p_mutation = 0;
  bool elitism = false;
};

// The operators a SimpleGa breeds and keeps elites with.
struct GaOperators {
  Scaling scaling;
  Selection selection;
  Crossover crossover;
  Mutation mutation;
  Elitism elitism;

  // GASimpleGA's: "linear", "roulette_wheel", "uniform", "flip", and "replace_worst" or "none".
  static GaOperators GaLib(bool elitism);
};

// GAlib's GASimpleGA with GARealGenome, as the thesis used it (Sections 2.2, 6.2.3),
// maximising; the optimizer "simple_ga", the default:
//   - the first population draws every gene uniformly from its allele set (then, beyond
//     GAlib, its first individuals are replaced by the seeds given);
//   - each generation selects parents by roulette wheel on linearly scaled fitness
//     ("linear", multiplier 1.2; "roulette_wheel");
//   - per pair of parents, with probability p_crossover, uniform crossover ("uniform");
//     otherwise the children are copies of the parents;
//   - each child is mutated by GAlib's FlipMutator ("flip", allele_mutation.h);
//   - with elitism, once the new population is evaluated, the previous best replaces the
//     new worst if the previous best was better ("replace_worst").
// Its draws, in order (GASimpleGA::step's):
//   InitialPopulation: RandomGenome per individual, first to last (seeds replace genomes
//     after they were drawn, so the stream goes on as unseeded);
//   Breed: per pair: Select mom, Select dad, Chance(p_crossover), the crossover's draws if
//     it hit, then the mutation's draws of the first child, then of the second; an odd
//     population's last child: Select, Select, Chance(p_crossover), then the crossover's
//     draws for one child, or one Next() choosing the parent to copy (top bit: mom), then
//     its mutation's draws;
//   Survivors: none.
// Stateless: SaveState() is always "".
// With other operators (the second constructor) the same loop breeds for other optimizers
// (tournament_mu_plus_lambda.h): the draws are then those of the operators given, in the
// same order.
class SimpleGa : public Optimizer {
 public:
  SimpleGa(std::vector<GeneInfo> genes, GaParameters parameters);
  SimpleGa(std::vector<GeneInfo> genes, GaParameters parameters, GaOperators operators);

  // The row of OptimizerTypes().
  static std::unique_ptr<Optimizer> Make(std::vector<GeneInfo> genes, const pb::GaSettings& settings);

  std::vector<Genome> InitialPopulation(Random& random, const std::vector<Genome>& seeds = {}) override;
  std::vector<Genome> Breed(const std::vector<Individual>& population, Random& random) override;
  std::vector<Individual> Survivors(const std::vector<Individual>& previous, std::vector<Individual> offspring,
                                    Random& random) override;

 private:
  void CrossOrCopy(const Genome& mom, const Genome& dad, Genome& sis, Genome& bro, Random& random) const;

  std::vector<GeneInfo> genes_;
  GaParameters parameters_;
  GaOperators operators_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_OPTIMIZER_SIMPLE_GA_H_
