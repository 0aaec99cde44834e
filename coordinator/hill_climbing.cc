#include "hill_climbing.h"

#include <algorithm>
#include <set>

namespace cgnp {
namespace {
constexpr std::uint64_t kSmallSet = 16;
}

std::vector<Genome> Neighbours(const Genome& genome, const std::vector<GeneInfo>& genes) {
  std::vector<Genome> out;
  for (size_t g = 0; g < genes.size(); ++g) {
    const AlleleSet& alleles = genes[g].alleles;
    const auto index = alleles.IndexOf(genome[g]);
    if (!index) continue;   // off its grid (an imported value): nothing to step from
    auto with = [&](std::uint64_t i) {
      Genome n = genome;
      n[g] = alleles.value(i);
      out.push_back(std::move(n));
    };
    if (alleles.size() <= kSmallSet) {
      for (std::uint64_t i = 0; i < alleles.size(); ++i)
        if (i != *index) with(i);
      continue;
    }
    for (std::uint64_t step = 1; step < alleles.size(); step *= 10) {
      if (*index >= step) with(*index - step);
      if (*index + step < alleles.size()) with(*index + step);
    }
  }
  return out;
}

std::vector<Individual> Climbers(const std::vector<Individual>& population, size_t count) {
  std::vector<Individual> climbers;
  std::set<Genome> seen;
  for (size_t i : RankByFitness(population)) {
    if (climbers.size() == count) break;
    if (seen.insert(population[i].genome).second) climbers.push_back(population[i]);
  }
  return climbers;
}

bool ClimbOneRound(std::vector<Individual>& climbers,
                   const std::vector<std::vector<Genome>>& neighbours,
                   const std::vector<std::vector<double>>& neighbour_fitness) {
  // The best strictly better neighbour, the first of equal ones: a confirmed round that tries
  // one and accepts it.
  return ClimbOneRoundConfirmed(climbers, neighbours, neighbour_fitness, 1,
                                [](const Genome&, const Genome&) { return true; });
}

bool ClimbOneRoundConfirmed(std::vector<Individual>& climbers, const std::vector<std::vector<Genome>>& neighbours,
                            const std::vector<std::vector<double>>& neighbour_fitness, int tries,
                            const std::function<bool(const Genome& from, const Genome& to)>& confirms) {
  bool moved = false;
  for (size_t c = 0; c < climbers.size(); ++c) {
    std::vector<size_t> better;
    for (size_t n = 0; n < neighbours[c].size(); ++n)
      if (neighbour_fitness[c][n] > climbers[c].fitness) better.push_back(n);
    std::stable_sort(better.begin(), better.end(),
                     [&](size_t a, size_t b) { return neighbour_fitness[c][a] > neighbour_fitness[c][b]; });
    if (better.size() > static_cast<size_t>(tries)) better.resize(tries);
    for (const size_t n : better)
      if (confirms(climbers[c].genome, neighbours[c][n])) {
        climbers[c] = Individual{neighbours[c][n], neighbour_fitness[c][n]};
        moved = true;
        break;
      }
  }
  return moved;
}

}  // namespace cgnp
