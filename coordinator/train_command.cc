#include "train_command.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "console_progress.h"
#include "dds/dds_config.h"
#include "dds_training.h"
#include "in_process_evaluator.h"
#include "local_workers.h"
#include "run_outputs/run_identity.h"
#include "trainer.h"
#include "seeded_training.h"
#include "shot_slicing.h"
#include "space_reserve.h"
#include "training_config.h"
#include "util/input_error.h"
#include "util/output_error.h"
#include "util/text_file.h"
#include "util/thread_pool.h"

namespace cgnp {
namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void OnInterrupt(int) {
  g_interrupted = true;
  std::signal(SIGINT, SIG_DFL);   // a second Ctrl-C ends the process at once
}

void SetUpLogging(const std::string& out_dir) {
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(out_dir + "/coordinator.log");
  auto logger = std::make_shared<spdlog::logger>("coordinator", spdlog::sinks_init_list{console, file});
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

}  // namespace

namespace {

// Throws InputError naming --out unless a file can be created in the folder `out`.
void CheckWritable(const std::string& out) {
  const std::string probe = out + "/.cgnp-write-test." + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) throw InputError(out + ": --out: cannot write in it: " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

void PrepareOutDir(const TrainOptions& o, const std::string& resume_file) {
  namespace fs = std::filesystem;
  try {
    const bool exists = fs::exists(o.out);
    if (exists && !fs::is_directory(o.out)) throw InputError(o.out + ": --out is not a folder");
    const bool empty = !exists || fs::is_empty(o.out);
    if (o.resume) {
      if (!fs::is_regular_file(o.out + "/" + resume_file))
        throw InputError(o.out + ": --resume: no " + resume_file + " to resume from");
      CheckWritable(o.out);
      return;
    }
    if (!empty && !o.force)
      throw InputError(o.out + ": --out is not empty; --resume continues the run in it, --force starts over");
    if (!empty) fs::remove_all(o.out);
    fs::create_directories(o.out);
  } catch (const fs::filesystem_error& e) {
    throw InputError(o.out + ": --out: " + e.code().message());
  }
  CheckWritable(o.out);
}

const std::atomic<bool>& CatchInterrupts() {
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
  return g_interrupted;
}

std::string ResumeCommand(const TrainOptions& o) {
  std::string cmd = "cgnp-coordinator train --config " + o.config + " --out " + o.out + " --resume";
  if (!o.preset.empty()) cmd += " --preset " + o.preset;
  if (o.seed) cmd += " --seed " + std::to_string(*o.seed);
  if (o.in_process) cmd += " --in-process";
  if (o.local_workers) cmd += " --local-workers " + std::to_string(o.local_workers);
  if (o.seeds > 1) cmd += " --seeds " + std::to_string(o.seeds);
  if (o.optimizer) cmd += " --optimizer " + *o.optimizer;
  return cmd;
}

namespace {

// A full disk (or another write failure) mid-run: every output is written through a temp
// file and a rename, so the last checkpoint stands; the reserve makes room for summary.json.
int OutputFailed(Trainer& trainer, SpaceReserve& reserve, const TrainOptions& options, const OutputError& e) {
  reserve.Release();
  spdlog::error("run failed: {}", e.what());
  try {
    trainer.WriteFailure("failed", e.what());
  } catch (const std::exception& again) {
    std::fprintf(stderr, "could not write summary.json with status \"failed\" either: %s\n", again.what());
  }
  spdlog::error("the last checkpoint stands. Once there is space, resume with:\n  {}", ResumeCommand(options));
  return 3;
}

// run.json: what the run is, for readers of the folder while it trains (run_identity.h).
void WriteIdentity(const TrainingPlan& plan, const std::string& run_id, const std::string& out) {
  WriteRunIdentity(JoinPath(out, kRunIdentityFile), RunIdentity{.run_id = run_id,
                                                               .name = plan.config.name(),
                                                               .config_path = plan.config_path,
                                                               .preset = plan.preset,
                                                               .config_content_hash = plan.config_content_hash});
}

}  // namespace

int RunTrain(const TrainOptions& options) {
  // The files flags name are checked before anything starts, as the config is.
  if (!options.in_process && !options.dds_config.empty()) dds::CheckDdsConfigFile(options.dds_config);
  if (!options.in_process && options.local_workers > 0)
    LocalWorkers::CheckBinary(options.worker_binary.empty() ? LocalWorkers::DefaultBinary() : options.worker_binary);
  if (options.seeds > 1) return RunSeededTraining(options);
  TrainingPlan plan = LoadTrainingPlan(options.config, options.preset, options.seed, options.optimizer);
  // After the config's hash: verification never changes results, so a run may be resumed with
  // or without it.
  if (options.verify_fraction) plan.config.mutable_dispatch()->set_verify_fraction(*options.verify_fraction);
  // Slices never change results either.
  if (options.shot_slices) {
    SetShotSlices(*options.shot_slices, "--shot-slices", *plan.config.mutable_dispatch());
    CheckShotSlices(plan.config.dispatch(), plan.definition.scenario(), "--shot-slices");
  }
  PrepareOutDir(options, "checkpoint.pb");
  SetUpLogging(options.out);
  SpaceReserve reserve(options.out);
  if (!reserve.error().empty()) spdlog::warn("{}", reserve.error());
  CatchInterrupts();
  spdlog::info("training {} (config {}, seed {}, {} genes, population {} x {} generations)", plan.config.name(),
               options.config, plan.config.seed(), plan.definition.genome_length(), plan.config.ga().population(),
               plan.config.ga().generations());
  ConsoleProgress console;
  std::unique_ptr<DdsTraining> dds;
  std::unique_ptr<Evaluator> evaluator;
  ProgressSink* progress = &console;
  if (options.in_process) {
    const int threads = ThreadsOrUsableCores(options.threads);
    spdlog::info("evaluating in this process on {} threads", threads);
    evaluator = std::make_unique<InProcessEvaluator>(plan.definition, threads,
                                                     plan.config.dispatch().max_task_failures(), &g_interrupted);
  } else {
    dds = std::make_unique<DdsTraining>(plan, options, &g_interrupted, &console);
    progress = dds.get();
  }
  Evaluator& farm = evaluator ? *evaluator : dds->evaluator();
  // Auto's workers: the threads in-process, the live workers over DDS.
  const int threads = options.in_process ? ThreadsOrUsableCores(options.threads) : 0;
  const int slices = ShotSlices(plan.config.dispatch());
  SlicingEvaluator slicing(farm, plan.definition.scenario(), slices,
                           [&farm, threads] { return threads > 0 ? threads : farm.workers_alive(); });
  if (slices != 1)
    spdlog::info("shot slices: {}", slices == 0 ? std::string("auto") : std::to_string(slices) + " per evaluation");
  Trainer trainer(plan, slicing, options.out, progress);
  try {
    WriteIdentity(plan, dds ? dds->run_id() : "", options.out);   // before generation 0
    const TrainingOutcome outcome = trainer.Run(options.resume);
    spdlog::info("done: best fitness {:.17g} (GA {:.17g}, hill climbing {:.17g}, local maximum {}), {} evaluations",
                 outcome.best_fitness, outcome.ga_best_fitness, outcome.hc_best_fitness,
                 outcome.hc_local_max_reached ? "reached" : "not reached", outcome.evaluations);
    spdlog::info("outputs in {}", options.out);
    return 0;
  } catch (const RunFailure& e) {
    trainer.WriteFailure("failed", e.what());
    spdlog::error("run failed: {}", e.what());
    return 3;
  } catch (const Interrupted&) {
    trainer.WriteFailure("interrupted", "interrupted; the checkpoint of the last finished generation stands");
    spdlog::warn("interrupted. Resume with:\n  {}", ResumeCommand(options));
    return 130;
  } catch (const OutputError& e) {
    return OutputFailed(trainer, reserve, options, e);
  }
}

}  // namespace cgnp
