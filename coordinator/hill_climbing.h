#ifndef CGNP_COORDINATOR_HILL_CLIMBING_H_
#define CGNP_COORDINATOR_HILL_CLIMBING_H_

#include <functional>
#include <vector>

#include "cgnp/genome.h"
#include "individual.h"

namespace cgnp {

// Hill climbing after the GA (thesis Code 6.2), repeated until no neighbour improves, so
// that every climber ends on a true local maximum (or the round limit stops it).
//
// Neighbours of a genome change one gene:
//   - a gene with at most 16 values (connections, comparison operators, repeats, start
//     node, enumerated sets) to each of its other values;
//   - a gene on a larger grid by +-1, +-10, +-100, ... grid steps (each power of ten
//     smaller than the grid), so that a climber can cross a 0.01 mm grid and still make
//     the finest move.
// Neighbours come gene by gene, smaller moves first, down before up.
std::vector<Genome> Neighbours(const Genome& genome, const std::vector<GeneInfo>& genes);

// The climbers: the best `count` distinct genomes of `population`, best first.
std::vector<Individual> Climbers(const std::vector<Individual>& population, size_t count);

// One round of steepest ascent: each climber moves to its best neighbour when that is
// strictly better (the first of equal ones). `neighbour_fitness[c]` holds the fitness of
// Neighbours(climbers[c].genome) in order. Returns whether any climber moved.
bool ClimbOneRound(std::vector<Individual>& climbers,
                   const std::vector<std::vector<Genome>>& neighbours,
                   const std::vector<std::vector<double>>& neighbour_fitness);

// The same round with each move confirmed (pb::Confirmation): a climber's neighbours better
// than it on the training shots are tried best first (the first of equal ones first), at
// most `tries` of them, and it moves to the first that `confirms(climber, neighbour)`
// accepts; when none is accepted it stays. Returns whether any climber moved.
bool ClimbOneRoundConfirmed(std::vector<Individual>& climbers, const std::vector<std::vector<Genome>>& neighbours,
                            const std::vector<std::vector<double>>& neighbour_fitness, int tries,
                            const std::function<bool(const Genome& from, const Genome& to)>& confirms);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_HILL_CLIMBING_H_
