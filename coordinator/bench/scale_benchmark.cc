// cgnp-scale-bench: issue 15's scale model. Generation time and worker utilisation over
// real DDS dispatch to 1, 2, 4, ..., 32 local worker processes whose evaluations only sleep
// for a synthetic cost (`cgnp-worker serve --test-noop-evaluation --test-cost-ms M
// --test-cost-sigma S`, task/synthetic_cost.h: log-normal, a long tail), so that 32 workers
// fit on two cores; then a model fitted to the small counts, checked on the largest, and its
// predictions at 100, 1,000 and 10,000 workers for the thesis preset's populations, with and
// without shot slices.
//
// The model of one generation of P tasks on N workers:
//
//   T(N, P) = b + d P + w N + S(N, tasks)
//
// S is the makespan of the generation's own task costs (known: drawn from the task ids)
// handed out as the dispatcher does (in task order into windows of 2 tasks per one-thread
// worker, refilled as each finishes one): the work and its stragglers. b is the barrier (a
// generation's fixed cost), d the coordinator's cost per task (sending, receiving, bookkeeping: serial), w the cost per worker (its writer, its
// status, discovery). b, d, w >= 0 are fitted by least squares on the measured T - S of every N
// up to --fit-up-to (default 16) and both populations; the figures of larger N are then
// predicted and compared. Shot slices (coordinator/shot_slicing.h, AutoSlices) turn P tasks
// into P K tasks of cost c / K each; they are predicted with the same fit (the reduction's
// cost is not measured here).
//
// Every participant uses the loopback config (--dds-config, default configs/dds/
// loopback.xml of the source tree); DDS domain --domain (default 214). It measures; it fails
// only when results are wrong (fitness = the genome's sum) or workers do not come.
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <numeric>
#include <queue>
#include <utility>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "dds/dds_config.h"
#include "dds/entity.h"
#include "dds/topics.h"
#include "dds_dispatcher.h"
#include "dispatch_schedule.h"
#include "local_workers.h"
#include "optimizer/simple_ga.h"
#include "scenarios/run_evaluator.h"
#include "shot_slicing.h"
#include "task/synthetic_cost.h"
#include "training_config.h"
#include "util/child_process.h"
#include "util/input_error.h"
#include "util/number_text.h"
#include "util/random.h"

namespace cgnp {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

struct Options {
  bool quick = false;
  std::vector<int> workers = {1, 2, 4, 8, 16, 32};
  int fit_up_to = 16;
  std::vector<int> populations = {120, 400};   // the thesis preset's: pursuit and rotation, the rest
  int generations = 5;
  SyntheticCost cost{20, 0.5};
  std::vector<double> predict_cost_ms = {20, 600};   // the benchmark's, and a 1000-shot keeper's
  std::vector<int> predict_workers = {100, 1000, 10000};
  int sliceable_runs = 192;   // runs a sliced evaluation may be cut into (quick pursuit's)
  int domain = 214;
  std::string dds_config, worker_binary, config;
};

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

double SelfCpuSeconds() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec / 1e6; };
  return s(usage.ru_utime) + s(usage.ru_stime);
}

// --- The model ---------------------------------------------------------------------------

// Makespan of `costs` as DispatchSchedule hands them out: in task order, in passes over the
// workers, each given at most its share of what is left (ceil(left / workers)) and never more
// than its `window` (DispatchSchedule::Window) minus what it holds; a worker that finishes a
// task is given more by the same rule. A task queued behind a slow one waits there: the
// stragglers.
double WindowedMakespan(const std::vector<double>& costs, int workers, int window) {
  const size_t n = costs.size();
  std::vector<std::vector<size_t>> queue(workers);   // each worker's tasks, in the order it runs them
  std::vector<size_t> running(workers, 0);           // index into queue[w] of the task it runs
  size_t next = 0;
  auto give = [&](int w) {   // one pass's worth for worker w
    const size_t share = (n - next + workers - 1) / workers;
    const size_t held = queue[w].size() - running[w];
    for (size_t k = 0; held + k < static_cast<size_t>(window) && k < share && next < n; ++k) queue[w].push_back(next++);
  };
  for (size_t before = n + 1; next < n && next != before;) {   // passes until the windows are full
    before = next;
    for (int w = 0; w < workers; ++w) give(w);
  }
  // (time a worker finishes its current task, worker)
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> finishing;
  for (int w = 0; w < workers; ++w)
    if (!queue[w].empty()) finishing.push({costs[queue[w][0]], w});
  double end = 0;
  while (!finishing.empty()) {
    const auto [t, w] = finishing.top();
    finishing.pop();
    end = std::max(end, t);
    ++running[w];
    give(w);
    if (running[w] < queue[w].size()) finishing.push({t + costs[queue[w][running[w]]], w});
  }
  return end;
}

// The makespan on one-thread workers of the default capacity (32 a thread), their windows
// as the dispatcher sizes them for tasks of the costs' mean.
double Makespan(const std::vector<double>& costs, int workers) {
  const double mean = std::accumulate(costs.begin(), costs.end(), 0.0) / costs.size();
  return WindowedMakespan(costs, workers, TaskWindow(1, 32, mean));
}

std::vector<double> Costs(std::uint64_t first_id, int tasks, const SyntheticCost& cost) {
  std::vector<double> c(tasks);
  for (int i = 0; i < tasks; ++i) c[i] = SyntheticCostSeconds(first_id + i, cost);
  return c;
}

struct Fit {
  double b = 0, d = 0, w = 0;
  double Overhead(double tasks, double workers) const { return b + d * tasks + w * workers; }
};

// Least squares of y = b + d x1 + w x2 over the parameters in `free` (the others 0): normal
// equations, Gaussian elimination. False when they are singular.
bool SolveLeastSquares(const std::vector<std::array<double, 3>>& points, const std::array<bool, 3>& free,
                       std::array<double, 3>& out) {
  double a[3][4] = {};
  for (const auto& [x1, x2, y] : points) {
    const double row[3] = {1, x1, x2};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) a[i][j] += row[i] * row[j];
      a[i][3] += row[i] * y;
    }
  }
  for (int i = 0; i < 3; ++i)
    if (!free[i]) {   // fixed at 0: its equation says so
      for (int j = 0; j < 4; ++j) a[i][j] = j == i ? 1 : 0;
      for (int r = 0; r < 3; ++r)
        if (r != i) a[r][i] = 0;
    }
  for (int i = 0; i < 3; ++i) {
    int pivot = i;
    for (int r = i + 1; r < 3; ++r)
      if (std::abs(a[r][i]) > std::abs(a[pivot][i])) pivot = r;
    std::swap(a[i], a[pivot]);
    if (std::abs(a[i][i]) < 1e-300) return false;
    for (int r = 0; r < 3; ++r) {
      if (r == i) continue;
      const double k = a[r][i] / a[i][i];
      for (int j = i; j < 4; ++j) a[r][j] -= k * a[i][j];
    }
  }
  for (int i = 0; i < 3; ++i) out[i] = a[i][3] / a[i][i];
  return true;
}

// The non-negative least-squares fit (a cost cannot be negative): the best of the fits over
// every subset of free parameters whose values are all >= 0.
Fit FitModel(const std::vector<std::array<double, 3>>& points) {
  double best_residual = INFINITY;
  Fit best;
  for (int mask = 0; mask < 8; ++mask) {
    const std::array<bool, 3> free = {(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
    std::array<double, 3> p{};
    if (!SolveLeastSquares(points, free, p) || p[0] < 0 || p[1] < 0 || p[2] < 0) continue;
    double residual = 0;
    for (const auto& [x1, x2, y] : points) residual += std::pow(y - (p[0] + p[1] * x1 + p[2] * x2), 2);
    if (residual < best_residual) {
      best_residual = residual;
      best = {p[0], p[1], p[2]};
    }
  }
  return best;   // mask 0 (all 0) always qualifies
}

// --- Measurement -------------------------------------------------------------------------

struct Measured {
  int workers = 0, population = 0;
  double seconds = 0;         // median generation time
  double makespan = 0;        // S of that generation
  double utilisation = 0;     // evaluation time / (workers x generation time), all generations
  double cpu_per_task = 0;    // this process, s
  double cpu = 0, wall = 0;   // this process's CPU and the wall clock over all generations, s
  double tasks = 0;           // over all generations
  double idle_cores = 0;      // this process's CPU between generations, with the workers up
};

class WorkerProcesses {
 public:
  WorkerProcesses(const Options& o, int n, const std::string& log_dir) {
    for (int i = 0; i < n; ++i)
      children_.emplace_back(
          std::vector<std::string>{o.worker_binary, "serve", "--threads", "1", "--domain", std::to_string(o.domain),
                                   "--dds-config", o.dds_config, "--test-noop-evaluation", "--test-cost-ms",
                                   Fixed(o.cost.mean_ms, 6), "--test-cost-sigma", Fixed(o.cost.sigma, 6)},
          ChildOptions{.stdout_path = log_dir + "/worker-" + std::to_string(n) + "-" + std::to_string(i) + ".log",
                       .stderr_path = kSameAsStdout,
                       .die_with_parent = true});
  }
  ~WorkerProcesses() {
    for (auto& c : children_) c.Signal(SIGTERM);
    for (auto& c : children_) c.Stop(Clock::now() + 5s);
  }

 private:
  std::vector<ChildProcess> children_;
};

std::vector<EvaluationTask> Tasks(const std::vector<Genome>& genomes, std::uint64_t& next_id) {
  std::vector<EvaluationTask> tasks;
  for (const Genome& g : genomes) tasks.push_back(EvaluationTask{next_id++, g});
  return tasks;
}

void Check(const std::vector<EvaluationTask>& tasks, const std::vector<TaskResult>& results) {
  for (size_t i = 0; i < tasks.size(); ++i) {
    const double sum = std::accumulate(tasks[i].genome.begin(), tasks[i].genome.end(), 0.0);
    if (!results[i].ok || results[i].fitness != sum)
      throw std::runtime_error("task " + std::to_string(tasks[i].task_id) + ": a wrong result");
  }
}

// Every population's generations at `n` workers.
std::vector<Measured> MeasureAt(const Options& o, int n, const TrainingPlan& plan, const std::vector<GeneInfo>& genes,
                                const std::string& log_dir, std::uint64_t& next_id) {
  WorkerProcesses workers(o, n, log_dir);
  const dds::Entity participant = dds::CreateParticipant(o.domain);
  pb::DispatchSettings settings = plan.config.dispatch();
  settings.set_no_worker_timeout_s(60);
  DdsDispatcher dispatcher(participant.get(), plan.definition, settings, nullptr);
  Random random(n);
  auto draw = [&](int p) {
    SimpleGa ga(genes, GaParameters{p, 0.9, 0.01, 1});
    return ga.InitialPopulation(random);
  };
  const auto deadline = Clock::now() + 90s;
  while (dispatcher.workers_seen() < n) {   // warm up: every worker has taken part
    const std::vector<Genome> warm = draw(std::max(2, n));
    std::vector<EvaluationTask> tasks = Tasks(warm, next_id);
    Check(tasks, dispatcher.EvaluateAll(tasks));
    if (Clock::now() > deadline)
      throw std::runtime_error(std::to_string(dispatcher.workers_seen()) + " of " + std::to_string(n) +
                               " workers took part within 90 s; logs in " + log_dir);
  }
  // Between generations: what N workers cost the coordinator with no task (their statuses,
  // liveliness, discovery's traffic, Cyclone's threads).
  const double idle_cpu0 = SelfCpuSeconds();
  const auto idle_start = Clock::now();
  std::this_thread::sleep_for(o.quick ? 200ms : 2s);
  const double idle_cores = (SelfCpuSeconds() - idle_cpu0) / Seconds(Clock::now() - idle_start);
  std::vector<Measured> out;
  for (const int p : o.populations) {
    Measured m{n, p};
    m.idle_cores = idle_cores;
    std::vector<std::pair<double, double>> generations;   // (seconds, makespan)
    double busy = 0, wall = 0;
    const double cpu0 = SelfCpuSeconds();
    for (int g = 0; g < o.generations; ++g) {
      const std::vector<EvaluationTask> tasks = Tasks(draw(p), next_id);
      const auto start = Clock::now();
      const std::vector<TaskResult> results = dispatcher.EvaluateAll(tasks);
      const double seconds = Seconds(Clock::now() - start);
      Check(tasks, results);
      for (const TaskResult& r : results) busy += r.seconds;
      wall += seconds;
      generations.emplace_back(seconds, Makespan(Costs(tasks.front().task_id, p, o.cost), n));
    }
    m.cpu = SelfCpuSeconds() - cpu0;
    m.wall = wall;
    m.tasks = static_cast<double>(p) * o.generations;
    m.cpu_per_task = m.cpu / m.tasks;
    std::sort(generations.begin(), generations.end());
    std::tie(m.seconds, m.makespan) = generations[generations.size() / 2];
    m.utilisation = busy / (n * wall);
    out.push_back(m);
    std::printf("  %2d workers, population %3d: generation %.3f s (median of %d), makespan of its costs %.3f s, "
                "utilisation %.1f%%, coordinator CPU %.1f us/task (idle: %.4f cores)\n",
                n, p, m.seconds, o.generations, m.makespan, 100 * m.utilisation, 1e6 * m.cpu_per_task, idle_cores);
    std::fflush(stdout);
  }
  return out;
}

// --- Report ------------------------------------------------------------------------------

// The coordinator's CPU: `idle` cores while a generation runs (waiting, statuses) and
// `per_task` seconds a task.
struct CpuFit {
  double idle = 0, per_task = 0;
  double per_worker = 0;   // cores per worker between generations (slope over the worker counts)
};

CpuFit FitCpu(const std::vector<Measured>& all) {
  std::vector<std::array<double, 3>> points;
  for (const Measured& m : all) points.push_back({m.wall, m.tasks, m.cpu});
  std::array<double, 3> p{};
  CpuFit fit;
  if (SolveLeastSquares(points, {false, true, true}, p) && p[1] >= 0 && p[2] >= 0) fit = {p[1], p[2]};
  std::vector<std::array<double, 3>> idle;   // idle cores = a + per_worker N (x2 unused)
  for (const Measured& m : all) idle.push_back({double(m.workers), 0, m.idle_cores});
  if (SolveLeastSquares(idle, {true, true, false}, p)) fit.per_worker = std::max(0.0, p[1]);
  return fit;
}

// A generation of `costs` cut into K slices each (a slice costs c / K) on `workers`.
double SlicedGenerationSeconds(const Fit& fit, const std::vector<double>& costs, int workers, int k) {
  std::vector<double> sliced;
  sliced.reserve(costs.size() * k);
  for (double c : costs)
    for (int i = 0; i < k; ++i) sliced.push_back(c / k);
  return fit.Overhead(static_cast<double>(costs.size()) * k, workers) + Makespan(sliced, workers);
}

void PrintPredictions(const Options& o, const Fit& fit, const CpuFit& cpu) {
  std::printf("\nPredicted for the thesis preset (generations of 120 tasks: pursuit, rotation; 400: defending,\n"
              "the keepers), synthetic costs of the benchmark's spread (sigma %.2f):\n",
              o.cost.sigma);
  std::printf("  %-9s %-10s %-7s %-24s %-26s %s\n", "mean cost", "population", "workers", "unsliced: generation s",
              "sliced, auto K: generation s", "coordinator CPU   the model's best K: generation s");
  for (const double mean_ms : o.predict_cost_ms) {
    const SyntheticCost cost{mean_ms, o.cost.sigma};
    for (const int p : {120, 400}) {
      for (const int n : o.predict_workers) {
        const std::vector<double> costs = Costs(1, p, cost);
        const double work = std::accumulate(costs.begin(), costs.end(), 0.0);
        const double whole = fit.Overhead(p, n) + Makespan(costs, n);
        const int k = AutoSlices(n, p, o.sliceable_runs);
        const double cut = SlicedGenerationSeconds(fit, costs, n, k);
        int best_k = 1;
        double best = whole;
        for (const int candidate : {2, 3, 4, 5, 6, 8, 10, 12, 16, 20, 25, 32, 40, 50, 64, 80, 100, 128, 160, 192, 256}) {
          if (candidate > o.sliceable_runs) break;
          const double t = SlicedGenerationSeconds(fit, costs, n, candidate);
          if (t < best) best = t, best_k = candidate;
        }
        const double cores = cpu.idle + cpu.per_worker * n + static_cast<double>(p) * k * cpu.per_task / cut;
        std::printf("  %6.0f ms %10d %7d %9.3f (use %5.1f%%)      %9.3f (K %3d, use %5.1f%%)   %5.2f cores    %9.3f (K %3d)\n",
                    mean_ms, p, n, whole, 100 * work / (n * whole), cut, k, 100 * work / (n * cut), cores, best, best_k);
      }
    }
  }
}

int Run(Options o) {
  if (o.quick) {
    o.workers = {1, 2, 3};
    o.fit_up_to = 2;
    o.populations = {8, 16};
    o.generations = 1;
    o.cost = {2, 0.5};
  }
  std::sort(o.workers.begin(), o.workers.end());
  if (std::count_if(o.workers.begin(), o.workers.end(), [&](int n) { return n <= o.fit_up_to; }) * o.populations.size() < 3 ||
      o.populations.size() < 2)
    throw InputError("--workers / --populations: the fit needs two populations and three points at most --fit-up-to");
  if (!std::filesystem::exists(o.dds_config)) throw InputError(o.dds_config + ": --dds-config: no such file");
  LocalWorkers::CheckBinary(o.worker_binary);
  spdlog::set_level(spdlog::level::warn);
  const std::string config_line = dds::SelectDdsConfig(o.dds_config);
  char dir_template[] = "/tmp/cgnp-scale-bench.XXXXXX";
  if (!::mkdtemp(dir_template)) throw std::runtime_error("mkdtemp failed");
  const std::string log_dir = dir_template;
  const TrainingPlan plan = LoadTrainingPlan(o.config, "", std::nullopt);
  const std::vector<GeneInfo> genes = ListGenes(RunEvaluator(plan.definition).network_template());
  std::printf("cgnp-scale-bench%s: %s; DDS domain %d; synthetic cost: mean %.1f ms, sigma %.2f (log-normal)\n",
              o.quick ? " --quick" : "", config_line.c_str(), o.domain, o.cost.mean_ms, o.cost.sigma);
  std::uint64_t next_id = 1;
  std::vector<Measured> all;
  for (const int n : o.workers)
    for (const Measured& m : MeasureAt(o, n, plan, genes, log_dir, next_id)) all.push_back(m);
  std::filesystem::remove_all(log_dir);

  std::vector<std::array<double, 3>> points;
  double cpu = 0;
  for (const Measured& m : all) {
    cpu += m.cpu_per_task / all.size();
    if (m.workers <= o.fit_up_to) points.push_back({double(m.population), double(m.workers), m.seconds - m.makespan});
  }
  const Fit fit = FitModel(points);
  std::printf("\nFit on %zu points (workers <= %d): barrier b = %.2f ms, per task d = %.1f us, per worker w = %.2f ms\n",
              points.size(), o.fit_up_to, 1e3 * fit.b, 1e6 * fit.d, 1e3 * fit.w);
  std::printf("  %-8s %-10s %-11s %-11s %-7s %-13s %s\n", "workers", "population", "measured s", "model s", "error",
              "utilisation", "model");
  double worst = 0;
  for (const Measured& m : all) {
    const double model = fit.Overhead(m.population, m.workers) + m.makespan;
    const double error = (model - m.seconds) / m.seconds;
    const double work = m.utilisation * m.workers * m.seconds;   // about the generation's evaluation time
    if (m.workers > o.fit_up_to) worst = std::max(worst, std::abs(error));
    std::printf("  %-8d %-10d %-11.3f %-11.3f %+6.1f%% %10.1f%% %9.1f%%%s\n", m.workers, m.population, m.seconds, model,
                100 * error, 100 * m.utilisation, 100 * work / (m.workers * model),
                m.workers > o.fit_up_to ? "  (predicted: not fitted)" : "");
  }
  std::printf("  largest error on the counts not fitted: %.1f%% (target: within 15%%)\n", 100 * worst);
  const CpuFit cpu_fit = FitCpu(all);
  std::printf("  coordinator CPU, fitted over every measurement: %.3f cores while waiting + %.1f us per task "
              "(the mean per task: %.1f us); between generations %.2e cores per worker\n",
              cpu_fit.idle, 1e6 * cpu_fit.per_task, 1e6 * cpu, cpu_fit.per_worker);
  PrintPredictions(o, fit, cpu_fit);
  return 0;
}

}  // namespace
}  // namespace cgnp

int main(int argc, char** argv) {
  cgnp::Options o;
  o.dds_config = std::string(CGNP_SOURCE_DIR) + "/configs/dds/loopback.xml";
  o.config = std::string(CGNP_SOURCE_DIR) + "/configs/smoke.textproto";
  o.worker_binary = cgnp::LocalWorkers::DefaultBinary();
  CLI::App app{"cgnp-scale-bench: generation time and worker use at 1-32 local workers, and a model of them"};
  app.add_flag("--quick", o.quick, "Tiny sizes: only that it runs (ctest's smoke run)");
  app.add_option("--workers", o.workers, "Worker counts measured")->check(CLI::Range(1, 64))->capture_default_str();
  app.add_option("--fit-up-to", o.fit_up_to, "Fit on worker counts up to this; predict the rest")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--populations", o.populations, "Tasks per generation (at least two values)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--generations", o.generations, "Generations per point (the median counts)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--cost-ms", o.cost.mean_ms, "Mean synthetic evaluation cost")
      ->check(CLI::Range(0.0, 60000.0))
      ->capture_default_str();
  app.add_option("--cost-sigma", o.cost.sigma, "Its log-normal spread")->check(CLI::Range(0.0, 3.0))->capture_default_str();
  app.add_option("--predict-cost-ms", o.predict_cost_ms, "Mean costs of the predictions")
      ->check(CLI::Range(0.001, 1e6))
      ->capture_default_str();
  app.add_option("--predict-workers", o.predict_workers, "Worker counts predicted")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  app.add_option("--domain", o.domain, "DDS domain")->check(CLI::Range(200, 219))->capture_default_str();
  app.add_option("--dds-config", o.dds_config, "Cyclone DDS config of every participant")->capture_default_str();
  app.add_option("--worker-binary", o.worker_binary, "cgnp-worker")->capture_default_str();
  app.add_option("--config", o.config, "Training config whose template the genomes fit")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }
  try {
    return cgnp::Run(o);
  } catch (const cgnp::InputError& e) {
    std::cerr << "cgnp-scale-bench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cgnp-scale-bench: error: " << e.what() << "\n";
    return 1;
  }
}
