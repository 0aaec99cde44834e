#include "optimizer/tournament_mu_plus_lambda.h"

#include "optimizer/plus_survival.h"
#include "optimizer/tournament.h"
#include "util/input_error.h"

namespace cgnp {
namespace {

GaOperators TournamentOperators(int tournament_size) {
  return {FindScaling("none"),
          [tournament_size](const std::vector<double>& f) { return std::make_unique<Tournament>(f, tournament_size); },
          FindCrossover("uniform"), FindMutation("flip"), FindElitism("none")};
}

}  // namespace

TournamentMuPlusLambda::TournamentMuPlusLambda(std::vector<GeneInfo> genes, GaParameters parameters,
                                               int tournament_size)
    : mu_(static_cast<size_t>(parameters.population)),
      breeding_(std::move(genes), parameters, TournamentOperators(tournament_size)) {}

std::unique_ptr<Optimizer> TournamentMuPlusLambda::Make(std::vector<GeneInfo> genes, const pb::GaSettings& settings) {
  pb::GaSettings resolved = settings;   // a plan's settings are resolved already; a test's may not be
  Resolve(resolved);
  const GaParameters parameters{resolved.population(), resolved.p_crossover(), resolved.p_mutation(), false};
  return std::make_unique<TournamentMuPlusLambda>(std::move(genes), parameters,
                                                  resolved.tournament_mu_plus_lambda().tournament_size());
}

void TournamentMuPlusLambda::Resolve(pb::GaSettings& settings) {
  pb::TournamentMuPlusLambdaSettings& s = *settings.mutable_tournament_mu_plus_lambda();
  if (s.tournament_size() == 0) s.set_tournament_size(kDefaultTournamentSize);
  if (s.tournament_size() < 1 || s.tournament_size() > settings.population())
    throw InputError("ga.tournament_mu_plus_lambda.tournament_size: must be 1..ga.population");
}

std::vector<Genome> TournamentMuPlusLambda::InitialPopulation(Random& random, const std::vector<Genome>& seeds) {
  return breeding_.InitialPopulation(random, seeds);
}

std::vector<Genome> TournamentMuPlusLambda::Breed(const std::vector<Individual>& population, Random& random) {
  return breeding_.Breed(population, random);
}

std::vector<Individual> TournamentMuPlusLambda::Survivors(const std::vector<Individual>& previous,
                                                          std::vector<Individual> offspring, Random&) {
  return PlusSurvivors(previous, offspring, mu_);
}

}  // namespace cgnp
