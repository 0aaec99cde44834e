#include "genetic_algorithm.h"

#include <algorithm>
#include <numeric>

namespace cgnp {
namespace {

constexpr double kScalingMultiplier = 1.2;

// GARouletteWheelSelector: cumulative shares of the scaled fitness over the population
// sorted best first; a uniform draw picks the first entry whose share exceeds it.
class RouletteWheel {
 public:
  explicit RouletteWheel(const std::vector<Individual>& population) {
    std::vector<double> raw;
    for (const Individual& i : population) raw.push_back(i.fitness);
    const std::vector<double> scaled = GeneticAlgorithm::LinearScaling(raw);
    order_.resize(population.size());
    std::iota(order_.begin(), order_.end(), 0);
    std::stable_sort(order_.begin(), order_.end(), [&](size_t a, size_t b) { return scaled[a] > scaled[b]; });
    const double best = scaled[order_.front()], worst = scaled[order_.back()];
    cumulative_.resize(order_.size());
    const double n = static_cast<double>(order_.size());
    if (best == worst || worst < 0) {
      for (size_t i = 0; i < order_.size(); ++i) cumulative_[i] = (i + 1) / n;
      return;
    }
    double sum = 0;
    for (size_t i = 0; i < order_.size(); ++i) cumulative_[i] = sum += scaled[order_[i]];
    for (double& c : cumulative_) c /= sum;
  }

  size_t Select(Random& random) const {
    const double cutoff = random.Uniform01();
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), cutoff);
    const size_t rank = std::min<size_t>(it - cumulative_.begin(), order_.size() - 1);
    return order_[rank];
  }

 private:
  std::vector<size_t> order_;
  std::vector<double> cumulative_;
};

}  // namespace

GeneticAlgorithm::GeneticAlgorithm(std::vector<GeneInfo> genes, GaParameters parameters)
    : genes_(std::move(genes)), parameters_(parameters) {}

double GeneticAlgorithm::RandomAllele(size_t gene, Random& random) const {
  const AlleleSet& alleles = genes_[gene].alleles;
  return alleles.value(random.Below(alleles.size()));
}

std::vector<Genome> GeneticAlgorithm::InitialPopulation(Random& random, const std::vector<Genome>& seeds) const {
  std::vector<Genome> population(parameters_.population, Genome(genes_.size()));
  for (Genome& genome : population)
    for (size_t g = genes_.size(); g-- > 0;) genome[g] = RandomAllele(g, random);
  for (size_t i = 0; i < seeds.size() && i < population.size(); ++i) population[i] = seeds[i];
  return population;
}

void GeneticAlgorithm::Mutate(Genome& genome, Random& random) const {
  const double p = parameters_.p_mutation;
  if (p <= 0 || genome.empty()) return;
  const double expected = p * static_cast<double>(genome.size());
  if (expected < 1.0) {
    for (size_t g = genome.size(); g-- > 0;)
      if (random.Chance(p)) genome[g] = RandomAllele(g, random);
    return;
  }
  for (int n = 0; n < expected; ++n) {
    const size_t g = random.Below(genome.size());
    genome[g] = RandomAllele(g, random);
  }
}

std::vector<Genome> GeneticAlgorithm::Breed(const std::vector<Individual>& population, Random& random) const {
  const RouletteWheel wheel(population);
  const size_t size = population.size(), length = genes_.size();
  std::vector<Genome> children;
  children.reserve(size);
  for (size_t i = 0; i + 1 < size; i += 2) {
    const Genome& mom = population[wheel.Select(random)].genome;
    const Genome& dad = population[wheel.Select(random)].genome;
    Genome sis = mom, bro = dad;
    if (random.Chance(parameters_.p_crossover))
      for (size_t g = length; g-- > 0;) {
        const bool from_mom = random.Next() >> 63;
        sis[g] = from_mom ? mom[g] : dad[g];
        bro[g] = from_mom ? dad[g] : mom[g];
      }
    Mutate(sis, random);
    Mutate(bro, random);
    children.push_back(std::move(sis));
    children.push_back(std::move(bro));
  }
  if (size % 2 != 0) {   // the last child of an odd population has one parent pair to itself
    const Genome& mom = population[wheel.Select(random)].genome;
    const Genome& dad = population[wheel.Select(random)].genome;
    Genome child(length);
    if (random.Chance(parameters_.p_crossover)) {
      for (size_t g = length; g-- > 0;) child[g] = (random.Next() >> 63) ? mom[g] : dad[g];
    } else {
      child = (random.Next() >> 63) ? mom : dad;
    }
    Mutate(child, random);
    children.push_back(std::move(child));
  }
  return children;
}

void GeneticAlgorithm::KeepElite(const std::vector<Individual>& previous, std::vector<Individual>& next) const {
  if (!parameters_.elitism || previous.empty() || next.empty()) return;
  const size_t best = RankByFitness(previous).front();
  const size_t worst = RankByFitness(next).back();
  const size_t next_best = RankByFitness(next).front();
  if (previous[best].fitness > next[next_best].fitness) next[worst] = previous[best];
}

std::vector<double> GeneticAlgorithm::LinearScaling(const std::vector<double>& fitness) {
  const double max = *std::max_element(fitness.begin(), fitness.end());
  const double min = *std::min_element(fitness.begin(), fitness.end());
  const double ave = std::accumulate(fitness.begin(), fitness.end(), 0.0) / static_cast<double>(fitness.size());
  const double c = kScalingMultiplier;
  double a = 1, b = 0;
  if (min > (c * ave - max) / (c - 1.0)) {
    const double delta = max - ave;
    if (delta > 0) {
      a = (c - 1.0) * ave / delta;
      b = ave * (max - c * ave) / delta;
    }
  } else {
    const double delta = ave - min;
    if (delta > 0) {
      a = ave / delta;
      b = -min * ave / delta;
    }
  }
  std::vector<double> scaled;
  for (double f : fitness) scaled.push_back(std::max(0.0, a * f + b));
  return scaled;
}

std::vector<size_t> RankByFitness(const std::vector<Individual>& population) {
  std::vector<size_t> order(population.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return population[a].fitness > population[b].fitness; });
  return order;
}

}  // namespace cgnp
