#include "seeded_training.h"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <limits>
#include <thread>

#include <spdlog/spdlog.h>

#include "local_workers.h"
#include "report/seed_summary.h"
#include "run_outputs/seeds_file.h"
#include "run_outputs/summary.h"
#include "training_config.h"
#include "util/child_process.h"
#include "util/input_error.h"
#include "util/text_file.h"
#include "util/thread_pool.h"

namespace cgnp {
namespace {

namespace fs = std::filesystem;

std::string ThisExecutable() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? "cgnp-coordinator" : self.string();
}

// What a seed's run folder says of it: its summary's status and fitness, "pending" when it
// has not written one.
SeedRun ReadSeedRun(const std::string& out, std::uint64_t seed) {
  SeedRun run{.seed = seed, .dir = SeedDirName(seed), .status = "pending"};
  const std::string summary_path = JoinPath(JoinPath(out, run.dir), kSummaryFile);
  if (!fs::is_regular_file(summary_path)) return run;
  const RunSummary summary = ReadSummary(summary_path);
  run.status = summary.status;
  run.best_fitness = summary.best_fitness;
  run.ga_best_fitness = summary.ga_best_fitness;
  return run;
}

SeedsRecord ReadSeedRuns(const std::string& out, const std::vector<std::uint64_t>& seeds) {
  SeedsRecord record;
  for (std::uint64_t seed : seeds) record.seeds.push_back(ReadSeedRun(out, seed));
  return record;
}

// On --resume, the folder's seeds.json must list the same seeds.
void CheckSameSeeds(const std::string& out, const std::vector<std::uint64_t>& seeds) {
  const std::string path = JoinPath(out, kSeedsFile);
  std::vector<std::uint64_t> listed;
  for (const SeedRun& s : ReadSeeds(path).seeds) listed.push_back(s.seed);
  if (listed != seeds)
    throw InputError(path + ": --resume: the folder's runs have seeds " + std::to_string(listed.front()) + ".." +
                     std::to_string(listed.back()) + " (" + std::to_string(listed.size()) +
                     "); give the same --seed and --seeds as when it started");
}

// The arguments of one seed's child coordinator: the same run, alone in its folder.
std::vector<std::string> ChildArguments(const TrainOptions& o, std::uint64_t seed, const std::string& dir,
                                        const SeedRun& run, int threads_each) {
  std::vector<std::string> args = {ThisExecutable(), "train", "--config", o.config, "--out", dir,
                                   "--seed", std::to_string(seed), "--domain", std::to_string(o.domain)};
  if (!o.preset.empty()) args.insert(args.end(), {"--preset", o.preset});
  if (!o.dds_config.empty()) args.insert(args.end(), {"--dds-config", o.dds_config});
  if (o.optimizer) args.insert(args.end(), {"--optimizer", *o.optimizer});
  if (o.verify_fraction) args.insert(args.end(), {"--verify-fraction", std::to_string(*o.verify_fraction)});
  if (o.shot_slices) args.insert(args.end(), {"--shot-slices", *o.shot_slices});
  if (o.in_process) args.insert(args.end(), {"--in-process", "--threads", std::to_string(threads_each)});
  const bool resumable = run.status != "pending" || fs::is_regular_file(JoinPath(dir, "checkpoint.pb"));
  args.push_back(o.resume && resumable ? "--resume" : "--force");
  return args;
}

// Waits for every child; on an interrupt, passes SIGTERM on to those still running (each
// saves its checkpoint). Returns the exit statuses.
std::vector<int> WaitForAll(std::vector<ChildProcess>& children, const std::atomic<bool>& interrupted) {
  bool passed_on = false;
  for (;;) {
    bool running = false;
    for (ChildProcess& c : children) running = c.Running() || running;
    if (!running) break;
    if (interrupted && !passed_on) {
      for (ChildProcess& c : children)
        if (c.Running()) c.Signal(SIGTERM);
      passed_on = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::vector<int> statuses;
  for (ChildProcess& c : children) statuses.push_back(c.Wait());
  return statuses;
}

// The exit status of the whole: the first failure's (3 over 130 over 2), else 0.
int CombinedStatus(const std::vector<int>& statuses) {
  for (int wanted : {3, 1, 130, 2})
    for (int s : statuses)
      if (s == wanted) return wanted;
  for (int s : statuses)
    if (s != 0) return 3;
  return 0;
}

void CopyChosenRun(const std::string& out, std::uint64_t seed) {
  const std::string from = JoinPath(out, SeedDirName(seed));
  for (const std::string& file : ChosenRunFiles()) {
    const std::string source = JoinPath(from, file);
    if (fs::is_regular_file(source)) WriteFileAtomically(JoinPath(out, file), ReadFile(source));
  }
}

void LogSpread(const SeedsRecord& record) {
  std::vector<double> fitness;
  for (const SeedRun& s : record.seeds) {
    spdlog::info("seed {}: best fitness {:.6g}", s.seed, s.best_fitness);
    fitness.push_back(s.best_fitness);
  }
  const report::Spread spread = report::SpreadOf(fitness);
  spdlog::info("{} seeds: training fitness {:.6g} \u00b1 {:.3g} (sd); the next stage takes seed {} (by training fitness)",
               record.seeds.size(), spread.mean, spread.sd, *record.chosen_seed);
}

}  // namespace

int RunSeededTraining(const TrainOptions& options) {
  const TrainingPlan plan = LoadTrainingPlan(options.config, options.preset, options.seed, options.optimizer);   // bad input first
  const std::uint64_t first = plan.config.seed();
  if (first > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(options.seeds - 1))
    throw InputError(options.config + ": --seeds " + std::to_string(options.seeds) + ": seeds " + std::to_string(first) +
                     ".. would pass 18446744073709551615 (the largest seed)");
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < options.seeds; ++k) seeds.push_back(first + static_cast<std::uint64_t>(k));
  PrepareOutDir(options, kSeedsFile);
  if (options.resume) CheckSameSeeds(options.out, seeds);
  const std::atomic<bool>& interrupted = CatchInterrupts();
  SeedsRecord record = ReadSeedRuns(options.out, seeds);
  WriteSeeds(JoinPath(options.out, kSeedsFile), record);

  std::unique_ptr<LocalWorkers> workers;
  if (!options.in_process && options.local_workers > 0) {
    const std::string binary = options.worker_binary.empty() ? LocalWorkers::DefaultBinary() : options.worker_binary;
    workers = std::make_unique<LocalWorkers>(binary, options.local_workers, options.domain, options.dds_config);
  }
  const int threads = ThreadsOrUsableCores(options.threads);
  const int threads_each = std::max(1, threads / options.seeds);
  std::vector<ChildProcess> children;
  for (size_t i = 0; i < seeds.size(); ++i) {
    if (record.seeds[i].status == kStatusDone) {
      spdlog::info("seed {}: already done", seeds[i]);
      continue;
    }
    const std::string dir = JoinPath(options.out, SeedDirName(seeds[i]));
    const std::string log = JoinPath(options.out, SeedDirName(seeds[i]) + ".log");
    spdlog::info("seed {}: training into {} (console: {})", seeds[i], dir, log);
    children.emplace_back(ChildArguments(options, seeds[i], dir, record.seeds[i], threads_each),
                          ChildOptions{.stdout_path = log, .stderr_path = kSameAsStdout, .process_group = 0,
                                       .die_with_parent = true});
  }
  const int status = CombinedStatus(WaitForAll(children, interrupted));
  workers.reset();
  record = ReadSeedRuns(options.out, seeds);
  if (status == 0) {
    record.chosen_seed = ChooseSeed(record.seeds);
    CopyChosenRun(options.out, *record.chosen_seed);
  }
  WriteSeeds(JoinPath(options.out, kSeedsFile), record);
  if (status == 0) {
    LogSpread(record);
    spdlog::info("outputs in {}", options.out);
  } else if (status == 130) {
    spdlog::warn("interrupted. Resume with:\n  {}", ResumeCommand(options));
  } else {
    spdlog::error("a run failed (exit status {}); see {}/seed_<S>.log", status, options.out);
  }
  return status;
}

}  // namespace cgnp
