#include "trainer.h"

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <numeric>
#include <set>
#include <thread>

#include <spdlog/spdlog.h>

#include "cgnp/network_io.h"
#include "hill_climbing.h"
#include "run_outputs/checkpoint_file.h"
#include "run_outputs/generations_csv.h"
#include "run_outputs/network_files.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

// Thrown when results the run used turn out wrong: Run starts over (StartReplay).
class ReplayNeeded : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

Trainer::Trainer(const TrainingPlan& plan, Evaluator& evaluator, std::string out_dir, ProgressSink* progress)
    : plan_(plan), evaluator_(evaluator), out_dir_(std::move(out_dir)), progress_(progress),
      template_(BuildNetwork(plan.definition.network(), BuildContext{"run definition", "", "", 0})),
      genes_(ListGenes(*template_)), effective_(*template_), state_(plan_, genes_) {
  if (plan_.config.hill_climbing().has_confirmation())
    confirmation_ = std::make_unique<ConfirmationShots>(
        plan_.definition, plan_.config.hill_climbing().confirmation(),
        static_cast<int>(std::max(1u, std::thread::hardware_concurrency())), nullptr);
}

std::vector<double> Trainer::EvaluateGenomes(const std::vector<Genome>& genomes) {
  // Results are kept by effective genome (EffectiveGenome): each distinct one not seen
  // before becomes one task, in order of first appearance. After a replay, results kept in
  // store_ count as evaluations, as they did the first time.
  std::vector<Genome> keys;
  for (const Genome& g : genomes) keys.push_back(effective_.Of(g));
  std::vector<EvaluationTask> tasks;
  std::set<Genome> pending;
  for (const Genome& key : keys) {
    if (search().cache.Find(key)) continue;
    if (const ResultCache::Entry* kept = store_.Find(key)) {
      search().cache.Put(key, *kept);
      ++search().evaluations;
    } else if (pending.insert(key).second) {
      tasks.push_back({state_.next_task_id++, key});
    }
  }
  const std::vector<TaskResult> results = evaluator_.EvaluateAll(tasks);
  for (size_t i = 0; i < tasks.size(); ++i)
    search().cache.Put(tasks[i].genome, ResultCache::Entry::Of(results[i]));
  search().evaluations += tasks.size();
  RedoQuarantinedResults();
  std::vector<double> fitness;
  for (const Genome& key : keys) fitness.push_back(search().cache.Find(key)->fitness);
  return fitness;
}

std::vector<Individual> Trainer::Evaluated(const std::vector<Genome>& genomes) {
  const std::vector<double> fitness = EvaluateGenomes(genomes);
  std::vector<Individual> out;
  for (size_t i = 0; i < genomes.size(); ++i) out.push_back(Individual{genomes[i], fitness[i]});
  return out;
}

void Trainer::AddRow(int generation, const std::vector<Individual>& individuals, double seconds) {
  double max = -INFINITY, min = INFINITY, sum = 0;
  for (const Individual& i : individuals) {
    max = std::max(max, i.fitness);
    min = std::min(min, i.fitness);
    sum += i.fitness;
  }
  search().rows.push_back(GenerationRow{.generation = generation,
                                        .max = max,
                                        .mean = sum / individuals.size(),
                                        .min = min,
                                        .evaluations = search().evaluations,
                                        .seconds = seconds});
}

void Trainer::Report(const std::string& phase, int generation, const std::vector<Individual>& individuals) {
  if (!progress_) return;
  dds::Progress r;
  r.phase = phase;
  r.generation = generation;
  r.generations = plan_.config.ga().generations();
  double sum = 0;
  r.best = -INFINITY;
  r.min = INFINITY;
  for (const Individual& i : individuals) {
    r.best = std::max(r.best, i.fitness);
    r.min = std::min(r.min, i.fitness);
    sum += i.fitness;
  }
  r.mean = individuals.empty() ? 0 : sum / individuals.size();
  r.evaluations_done = search().evaluations;
  r.evaluations_total = static_cast<std::uint64_t>(plan_.config.ga().population()) * (r.generations + 1);
  r.workers_alive = evaluator_.workers_alive();
  r.elapsed_s = TrainingSeconds();
  if (phase == "ga" && generation >= 0 && generation < r.generations)
    r.eta_s = r.elapsed_s / (generation + 1) * (r.generations - generation);
  progress_->Report(r);
}

void Trainer::StartGa() {
  row_started_ = std::chrono::steady_clock::now();
  std::vector<Genome> seeds;
  if (plan_.config.ga().seed_with_template()) seeds.push_back(Encode(*template_));
  search().population = Evaluated(search().optimizer->InitialPopulation(search().random, seeds));
  search().generation = 0;
  AddRow(0, search().population, Seconds(row_started_));
  WriteNetwork(kGen0BestNetworkFile, BestOf(search().population).genome);   // before the checkpoint that implies it
  SaveCheckpoint();
  Report("ga", 0, search().population);
}

void Trainer::RunGa() {
  if (search().generation < 0) StartGa();
  while (search().generation < plan_.config.ga().generations()) {
    row_started_ = std::chrono::steady_clock::now();
    SearchState& s = search();
    std::vector<Individual> offspring = Evaluated(s.optimizer->Breed(s.population, s.random));
    s.population = s.optimizer->Survivors(s.population, std::move(offspring), s.random);
    ++s.generation;
    AddRow(s.generation, s.population, Seconds(row_started_));
    SaveCheckpoint();
    Report("ga", s.generation, s.population);
  }
  const Individual& ga_best = BestOf(search().population);
  search().ga_best = ga_best.fitness;
  WriteNetwork(kGaBestNetworkFile, ga_best.genome);
}

void Trainer::RunHillClimbing() {
  const pb::HillClimbing& hc = plan_.config.hill_climbing();
  if (!hc.enabled()) return;
  if (search().hc_round == 0 && search().climbers.empty()) {
    const size_t count = static_cast<size_t>(std::ceil(hc.top_fraction() * search().population.size()));
    search().climbers = Climbers(search().population, std::max<size_t>(1, count));
  }
  const int generations = plan_.config.ga().generations();
  while (!search().hc_local_max && search().hc_round < hc.max_rounds()) {
    row_started_ = std::chrono::steady_clock::now();
    std::vector<std::vector<Genome>> neighbours;
    std::vector<Genome> all;
    for (const Individual& c : search().climbers) {
      neighbours.push_back(Neighbours(c.genome, genes_));
      all.insert(all.end(), neighbours.back().begin(), neighbours.back().end());
    }
    CountClimberEvaluations(neighbours);
    const std::vector<double> fitness = EvaluateGenomes(all);
    std::vector<std::vector<double>> per_climber;
    size_t k = 0;
    for (const auto& n : neighbours) {
      per_climber.emplace_back(fitness.begin() + k, fitness.begin() + k + n.size());
      k += n.size();
    }
    const std::vector<Individual> before = search().climbers;
    search().hc_local_max =
        confirmation_ ? !ClimbOneRoundConfirmed(search().climbers, neighbours, per_climber, hc.confirmation().tries(),
                                                [this](const Genome& from, const Genome& to) { return Confirms(from, to); })
                      : !ClimbOneRound(search().climbers, neighbours, per_climber);
    CountClimberMoves(before);
    ++search().hc_round;
    AddRow(generations + search().hc_round, search().climbers, Seconds(row_started_));
    SaveCheckpoint();
    Report("hill_climbing", generations + search().hc_round, search().climbers);
  }
}

bool Trainer::Confirms(const Genome& from_genome, const Genome& to_genome) {
  const Genome from = effective_.Of(from_genome), to = effective_.Of(to_genome);
  std::vector<Genome> missing;
  for (const Genome* g : {&from, &to})
    if (!search().confirmed.Find(*g) && (missing.empty() || missing.front() != *g)) missing.push_back(*g);
  if (!missing.empty()) {
    const std::vector<double> fitness = confirmation_->Fitness(missing);
    for (size_t i = 0; i < missing.size(); ++i) {
      ResultCache::Entry entry;
      entry.fitness = fitness[i];
      search().confirmed.Put(missing[i], std::move(entry));
    }
  }
  return search().confirmed.Find(to)->fitness > search().confirmed.Find(from)->fitness;
}

void Trainer::CountClimberEvaluations(const std::vector<std::vector<Genome>>& neighbours) {
  // What EvaluateGenomes will count: genomes not in the cache, each once, in this order.
  std::vector<std::uint64_t>& counts = search().climber_evaluations;
  counts.resize(neighbours.size(), 0);
  std::set<Genome> seen;
  for (size_t c = 0; c < neighbours.size(); ++c)
    for (const Genome& g : neighbours[c]) {
      const Genome key = effective_.Of(g);
      if (!search().cache.Find(key) && seen.insert(key).second) ++counts[c];
    }
}

void Trainer::CountClimberMoves(const std::vector<Individual>& before) {
  std::vector<int>& moves = search().climber_moves;
  moves.resize(before.size(), 0);
  for (size_t c = 0; c < before.size(); ++c)
    if (search().climbers[c].fitness > before[c].fitness) ++moves[c];
}

std::vector<ClimberSummary> Trainer::ClimberAccounts() const {
  const SearchState& s = search();
  if (s.climbers.empty()) return {};
  // The climbers started as the best distinct genomes of the final GA population, which
  // hill climbing leaves as it is: chosen again, they are where each climber began.
  std::vector<double> start, end;
  for (const Individual& c : Climbers(s.population, s.climbers.size())) start.push_back(c.fitness);
  for (const Individual& c : s.climbers) end.push_back(c.fitness);
  return SummariseClimbers(start, end, s.climber_evaluations, s.climber_moves);
}

const Individual& Trainer::BestOf(const std::vector<Individual>& individuals) {
  return individuals[RankByFitness(individuals).front()];
}

Individual Trainer::Best() const {
  Individual best = BestOf(search().population);
  for (const Individual& c : search().climbers)
    if (c.fitness > best.fitness) best = c;
  return best;
}

void Trainer::RedoQuarantinedResults() {
  bool wrong = false;
  std::string who;
  for (const std::string& worker : evaluator_.quarantined()) {
    if (!state_.quarantined.insert(worker).second) continue;
    std::vector<EvaluationTask> tasks;
    for (const ResultCache* results : {&search().cache, &store_})
      for (const Genome& g : results->From(worker)) tasks.push_back({state_.next_task_id++, g, {worker}});
    spdlog::warn("evaluating again the {} results worker {} gave", tasks.size(), worker);
    const std::vector<TaskResult> again = evaluator_.EvaluateAll(tasks);
    for (size_t i = 0; i < tasks.size(); ++i) {
      ResultCache& holder = search().cache.Find(tasks[i].genome) ? search().cache : store_;
      const ResultCache::Entry redone = ResultCache::Entry::Of(again[i]);
      if (!holder.Find(tasks[i].genome)->SameValue(redone)) {
        wrong = true;
        who = worker;
      }
      holder.Put(tasks[i].genome, redone);
    }
  }
  if (wrong) throw ReplayNeeded("results of worker " + who + " were wrong");
}

void Trainer::StartReplay(const std::string& why) {
  ++replays_;
  spdlog::warn("{}: replaying the run from its first generation, keeping every correct result", why);
  store_.Absorb(std::move(search().cache));
  search() = SearchState(plan_, genes_);
}

TrainingOutcome Trainer::Run(bool resume) {
  started_ = std::chrono::steady_clock::now();
  if (resume) LoadCheckpoint();
  for (;;) {
    try {
      RunGa();
      RunHillClimbing();
      break;
    } catch (const ReplayNeeded& replay) {
      StartReplay(replay.what());
    }
  }
  const SearchState& s = search();
  TrainingOutcome outcome;
  outcome.best_fitness = Best().fitness;
  outcome.ga_best_fitness = s.ga_best;
  outcome.hc_best_fitness = s.climbers.empty() ? s.ga_best : s.climbers[RankByFitness(s.climbers).front()].fitness;
  outcome.hc_local_max_reached = s.hc_local_max;
  outcome.evaluations = s.evaluations;
  WriteOutputs(outcome);
  Report("done", s.generation + s.hc_round, s.climbers.empty() ? s.population : s.climbers);
  return outcome;
}

double Trainer::TrainingSeconds() const { return state_.seconds_before + Seconds(started_); }

void Trainer::SaveCheckpoint() {
  WriteCheckpoint(JoinPath(out_dir_, kCheckpointFile), state_.ToCheckpoint(plan_.config_hash, TrainingSeconds()));
}

void Trainer::LoadCheckpoint() {
  const std::string path = JoinPath(out_dir_, kCheckpointFile);
  state_ = RunState::FromCheckpoint(ReadCheckpoint(path, plan_.config_hash), plan_, genes_, path);
  for (const std::string& worker : state_.quarantined) evaluator_.Quarantine(worker);
}

void Trainer::WriteNetwork(const std::string& file, const Genome& genome) const {
  const auto network = Decode(*template_, genome);
  WriteFileAtomically(JoinPath(out_dir_, file), NetworkToText(NetworkToProto(*network, true)));
}

void Trainer::WriteOutputs(const TrainingOutcome& outcome) {
  const Individual best = Best();
  WriteNetwork(kBestNetworkFile, best.genome);
  WriteGenerations(JoinPath(out_dir_, kGenerationsFile), search().rows);
  RunSummary summary = SummaryOfRun(kStatusDone);
  summary.best_fitness = outcome.best_fitness;
  summary.ga_best_fitness = outcome.ga_best_fitness;
  summary.hc_best_fitness = outcome.hc_best_fitness;
  summary.hc_local_max_reached = outcome.hc_local_max_reached;
  if (const ResultCache::Entry* e = search().cache.Find(effective_.Of(best.genome))) summary.best_metrics = e->metrics;
  if (plan_.config.ga().seed_with_template())
    if (const ResultCache::Entry* e = search().cache.Find(effective_.Of(Encode(*template_)))) summary.template_fitness = e->fitness;
  summary.dispatch["replays"] = replays_;
  WriteSummary(JoinPath(out_dir_, kSummaryFile), summary);
}

RunSummary Trainer::SummaryOfRun(const std::string& status) const {
  RunSummary s;
  s.name = plan_.config.name();
  s.preset = plan_.preset;
  s.optimizer = plan_.optimizer_override;
  s.config_path = plan_.config_path;
  s.config_content_hash = plan_.config_content_hash;
  s.status = status;
  s.hc_rounds = search().hc_round;
  s.evaluations = search().evaluations;
  // The GA's share is the count at its last generation's row (rows are 0..G, then rounds).
  const size_t generations = static_cast<size_t>(plan_.config.ga().generations());
  s.ga_evaluations = search().rows.size() > generations ? search().rows[generations].evaluations : s.evaluations;
  s.hc_evaluations = s.evaluations - s.ga_evaluations;
  s.climber_evaluations = search().climber_evaluations;
  if (confirmation_) s.confirmation_evaluations = search().confirmed.size() * confirmation_->seeds();
  s.climbers = ClimberAccounts();
  s.wall_seconds = TrainingSeconds();
  s.workers_seen = evaluator_.workers_seen();
  s.dispatch = evaluator_.Counters();
  return s;
}

void Trainer::WriteFailure(const std::string& status, const std::string& message) {
  RunSummary summary = SummaryOfRun(status);
  summary.message = message;
  summary.generation = search().generation;
  WriteSummary(JoinPath(out_dir_, kSummaryFile), summary);
}

}  // namespace cgnp
