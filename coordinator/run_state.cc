#include "run_state.h"

#include "run_outputs/checkpoint_file.h"
#include "util/input_error.h"

namespace cgnp {
namespace {

// The GA's random stream of the run's seed.
constexpr std::uint64_t kGaStream = 0;

void ToProto(const std::vector<Individual>& in, google::protobuf::RepeatedPtrField<pb::Individual>* out) {
  for (const Individual& i : in) {
    pb::Individual* p = out->Add();
    p->mutable_genome()->Assign(i.genome.begin(), i.genome.end());
    p->set_fitness(i.fitness);
  }
}

std::vector<Individual> FromProto(const google::protobuf::RepeatedPtrField<pb::Individual>& in) {
  std::vector<Individual> out;
  for (const pb::Individual& p : in) out.push_back(Individual{Genome(p.genome().begin(), p.genome().end()), p.fitness()});
  return out;
}

// A checkpoint from before training_seconds: the rows' seconds (without the time lost to
// interruptions).
double SumOfRowSeconds(const std::vector<GenerationRow>& rows) {
  double sum = 0;
  for (const GenerationRow& row : rows) sum += row.seconds;
  return sum;
}

}  // namespace

SearchState::SearchState(const TrainingPlan& plan, const std::vector<GeneInfo>& genes)
    : optimizer(MakeOptimizer(genes, plan.config.ga())), random(Random::Derive(plan.config.seed(), kGaStream)) {}

pb::Checkpoint RunState::ToCheckpoint(const std::string& config_hash, double training_seconds) const {
  const SearchState& s = search;
  pb::Checkpoint c;
  c.set_config_hash(config_hash);
  c.set_phase(s.hc_round > 0 ? "hill_climbing" : "ga");
  c.set_generation(s.generation);
  ToProto(s.population, c.mutable_population());
  for (std::uint64_t word : s.random.state()) c.add_random_state(word);
  s.cache.SaveTo(c.mutable_cache());
  s.confirmed.SaveTo(c.mutable_confirmed());
  for (const GenerationRow& row : s.rows) c.add_csv_rows(FormatGenerationRow(row));
  c.set_hc_round(s.hc_round);
  ToProto(s.climbers, c.mutable_climbers());
  c.set_hc_local_max_reached(s.hc_local_max);
  c.set_evaluations(s.evaluations);
  for (std::uint64_t n : s.climber_evaluations) c.add_climber_evaluations(n);
  for (int n : s.climber_moves) c.add_climber_moves(n);
  c.set_ga_best_fitness(s.ga_best);
  c.set_optimizer_state(s.optimizer->SaveState());
  c.set_next_task_id(next_task_id);
  c.set_training_seconds(training_seconds);
  for (const std::string& worker : quarantined) c.add_quarantined_workers(worker);
  return c;
}

RunState RunState::FromCheckpoint(const pb::Checkpoint& c, const TrainingPlan& plan, const std::vector<GeneInfo>& genes,
                                  const std::string& where) {
  if (c.random_state_size() != 4) throw InputError(where + ": damaged random state");
  RunState state(plan, genes);
  SearchState& s = state.search;
  s.optimizer->RestoreState(c.optimizer_state());
  s.random.set_state({c.random_state(0), c.random_state(1), c.random_state(2), c.random_state(3)});
  s.cache.LoadFrom(c.cache());
  s.confirmed.LoadFrom(c.confirmed());
  s.generation = c.generation();
  s.population = FromProto(c.population());
  s.hc_round = c.hc_round();
  s.climbers = FromProto(c.climbers());
  s.hc_local_max = c.hc_local_max_reached();
  s.evaluations = c.evaluations();
  s.climber_evaluations.assign(c.climber_evaluations().begin(), c.climber_evaluations().end());
  s.climber_moves.assign(c.climber_moves().begin(), c.climber_moves().end());
  s.ga_best = c.ga_best_fitness();
  s.rows = CheckpointRows(c, where);
  state.next_task_id = c.next_task_id();
  state.seconds_before = c.training_seconds() > 0 ? c.training_seconds() : SumOfRowSeconds(s.rows);
  state.quarantined.insert(c.quarantined_workers().begin(), c.quarantined_workers().end());
  return state;
}

}  // namespace cgnp
