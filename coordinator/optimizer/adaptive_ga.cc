#include "optimizer/adaptive_ga.h"

#include <algorithm>

#include "util/input_error.h"

namespace cgnp {
namespace {

// (fmax - f) / (fmax - favg) of a population that is not flat, in [0, 1] for f >= favg.
double Ratio(const FitnessSpread& spread, double f) {
  return std::clamp((spread.max - f) / (spread.max - spread.average), 0.0, 1.0);
}

// The paper's rule: k_above x the ratio at or above the average, k_below below it, and
// k_above (the ratio at the average) in a flat population.
double Rate(const FitnessSpread& spread, double f, double k_above, double k_below) {
  if (spread.flat) return k_above;
  return f >= spread.average ? k_above * Ratio(spread, f) : k_below;
}

// One constant of the settings, its default when unset; InputError when outside [0, 1].
double Constant(bool has, double value, double fallback, const char* field) {
  const double k = has ? value : fallback;
  if (!(k >= 0 && k <= 1)) throw InputError(std::string("ga.adaptive_ga.") + field + ": must be in [0, 1]");
  return k;
}

}  // namespace

FitnessSpread SpreadOf(const std::vector<Individual>& population) {
  FitnessSpread spread;
  if (population.empty()) return spread;
  double min = population.front().fitness, sum = 0;
  spread.max = min;
  for (const Individual& i : population) {
    spread.max = std::max(spread.max, i.fitness);
    min = std::min(min, i.fitness);
    sum += i.fitness;
  }
  spread.average = sum / static_cast<double>(population.size());
  // All equal, or so nearly that the mean rounds up to the maximum: no spread to divide by.
  spread.flat = min == spread.max || !(spread.max > spread.average);
  return spread;
}

double AdaptiveCrossoverRate(const AdaptiveRates& rates, const FitnessSpread& spread, double better_parent) {
  return Rate(spread, better_parent, rates.k1, rates.k3);
}

double AdaptiveMutationRate(const AdaptiveRates& rates, const FitnessSpread& spread, double fitness) {
  return std::max(rates.default_p_mutation, Rate(spread, fitness, rates.k2, rates.k4));
}

AdaptiveGa::AdaptiveGa(std::vector<GeneInfo> genes, int population, bool elitism, AdaptiveRates rates)
    : genes_(genes), rates_(rates), simple_(std::move(genes), GaParameters{population, 0, 0, elitism}),
      operators_(GaOperators::GaLib(elitism)) {}

std::unique_ptr<Optimizer> AdaptiveGa::Make(std::vector<GeneInfo> genes, const pb::GaSettings& settings) {
  pb::GaSettings resolved = settings;   // a plan's settings are resolved already; a test's may not be
  Resolve(resolved);
  const pb::AdaptiveGaSettings& s = resolved.adaptive_ga();
  const AdaptiveRates rates{s.k1(), s.k2(), s.k3(), s.k4(), s.default_p_mutation()};
  // Elitism's default is the plan's (training_config.cc), as for the other optimizers.
  return std::make_unique<AdaptiveGa>(std::move(genes), settings.population(), settings.elitism(), rates);
}

void AdaptiveGa::Resolve(pb::GaSettings& settings) {
  pb::AdaptiveGaSettings& s = *settings.mutable_adaptive_ga();
  const AdaptiveRates paper;
  s.set_k1(Constant(s.has_k1(), s.k1(), paper.k1, "k1"));
  s.set_k2(Constant(s.has_k2(), s.k2(), paper.k2, "k2"));
  s.set_k3(Constant(s.has_k3(), s.k3(), paper.k3, "k3"));
  s.set_k4(Constant(s.has_k4(), s.k4(), paper.k4, "k4"));
  s.set_default_p_mutation(
      Constant(s.has_default_p_mutation(), s.default_p_mutation(), paper.default_p_mutation, "default_p_mutation"));
}

std::vector<Genome> AdaptiveGa::InitialPopulation(Random& random, const std::vector<Genome>& seeds) {
  return simple_.InitialPopulation(random, seeds);
}

void AdaptiveGa::BreedPair(const Individual& mom, const Individual& dad, const FitnessSpread& spread, Genome& sis,
                           Genome* bro, Random& random) const {
  auto mutate = [&](Genome& child, double f) {
    operators_.mutation(child, genes_, AdaptiveMutationRate(rates_, spread, f), random);
  };
  const double better = std::max(mom.fitness, dad.fitness);
  if (random.Chance(AdaptiveCrossoverRate(rates_, spread, better))) {
    operators_.crossover(mom.genome, dad.genome, &sis, bro, random);
    mutate(sis, better);
    if (bro) mutate(*bro, better);
  } else if (bro) {
    sis = mom.genome;
    *bro = dad.genome;
    mutate(sis, mom.fitness);
    mutate(*bro, dad.fitness);
  } else {
    const bool from_mom = random.Next() >> 63;
    sis = from_mom ? mom.genome : dad.genome;
    mutate(sis, from_mom ? mom.fitness : dad.fitness);
  }
}

std::vector<Genome> AdaptiveGa::Breed(const std::vector<Individual>& population, Random& random) {
  std::vector<double> fitness;
  for (const Individual& i : population) fitness.push_back(i.fitness);
  const std::unique_ptr<Selector> selector = operators_.selection(operators_.scaling(fitness));
  const FitnessSpread spread = SpreadOf(population);
  auto parent = [&]() -> const Individual& { return population[selector->Select(random)]; };
  std::vector<Genome> children(population.size());
  for (size_t i = 0; i + 1 < population.size(); i += 2) {
    const Individual& mom = parent();
    const Individual& dad = parent();
    BreedPair(mom, dad, spread, children[i], &children[i + 1], random);
  }
  if (population.size() % 2 != 0) {   // the last child of an odd population has a pair to itself
    const Individual& mom = parent();
    const Individual& dad = parent();
    BreedPair(mom, dad, spread, children.back(), nullptr, random);
  }
  return children;
}

std::vector<Individual> AdaptiveGa::Survivors(const std::vector<Individual>& previous,
                                              std::vector<Individual> offspring, Random& random) {
  return simple_.Survivors(previous, std::move(offspring), random);
}

}  // namespace cgnp
