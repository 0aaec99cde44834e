#include "cli/serve_command.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "service/faulty_evaluator.h"
#include "service/task_evaluator.h"
#include "service/worker_service.h"
#include "util/thread_pool.h"

namespace cgnp {
namespace {

// The write end of the self-pipe; the signal handler only writes the signal's number to it.
int g_stop_pipe_write = -1;

extern "C" void OnStopSignal(int signal) {
  const int saved = errno;
  const unsigned char byte = static_cast<unsigned char>(signal);
  [[maybe_unused]] const ssize_t ignored = ::write(g_stop_pipe_write, &byte, 1);
  errno = saved;
}

// Catches SIGINT and SIGTERM for as long as it lives: the handler writes to a pipe, a
// watcher thread reads it and calls the forwarded stop function (which may do anything).
class StopSignals {
 public:
  explicit StopSignals(std::shared_ptr<spdlog::logger> log) : log_(std::move(log)) {
    if (::pipe2(pipe_, O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "pipe2");
    g_stop_pipe_write = pipe_[1];
    watcher_ = std::thread([this] { Watch(); });
    struct sigaction action {};
    action.sa_handler = OnStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    ::sigaction(SIGINT, &action, &old_int_);
    ::sigaction(SIGTERM, &action, &old_term_);
  }

  ~StopSignals() {
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
    const unsigned char quit = 0;
    [[maybe_unused]] const ssize_t ignored = ::write(pipe_[1], &quit, 1);
    watcher_.join();
    g_stop_pipe_write = -1;
    ::close(pipe_[0]);
    ::close(pipe_[1]);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // Calls `stop` on every signal from now on, and at once when one came already; an empty
  // function forwards nowhere.
  void Forward(std::function<void()> stop) {
    std::lock_guard lock(mutex_);
    stop_ = std::move(stop);
    if (signalled_ && stop_) stop_();
  }

 private:
  void Watch() {
    for (;;) {
      unsigned char byte = 0;
      const ssize_t n = ::read(pipe_[0], &byte, 1);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0 || byte == 0) return;
      log_->info("{} received: stopping", byte == SIGINT ? "SIGINT" : byte == SIGTERM ? "SIGTERM" : "a signal");
      std::lock_guard lock(mutex_);
      signalled_ = true;
      if (stop_) stop_();
    }
  }

  std::shared_ptr<spdlog::logger> log_;
  int pipe_[2] = {-1, -1};
  std::thread watcher_;
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
  std::mutex mutex_;
  std::function<void()> stop_;
  bool signalled_ = false;
};

// The options of `serve`: the service's, and the faults its hidden test switches ask for.
struct ServeOptions {
  WorkerOptions service;
  TestFaults faults;
};

// The evaluation the service uses: the run's own, behind FaultyEvaluator when a test
// switch asks for faults.
std::shared_ptr<TaskEvaluator> MakeEvaluator(const TestFaults& faults, std::shared_ptr<spdlog::logger> log) {
  auto evaluator = std::make_shared<RunTaskEvaluator>();
  if (!faults.any()) return evaluator;
  return std::make_shared<FaultyEvaluator>(evaluator, faults, std::move(log));
}

int RunServe(const ServeOptions& serve) {
  auto log = std::make_shared<spdlog::logger>("cgnp-worker", std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  log->flush_on(spdlog::level::info);
  StopSignals signals(log);   // before the service, so that an early signal is not fatal
  bool abandoned = false;
  {
    WorkerService service(serve.service, log, MakeEvaluator(serve.faults, log));
    signals.Forward([&service] { service.Stop(); });
    struct Unforward {
      StopSignals& signals;
      ~Unforward() { signals.Forward(nullptr); }
    } unforward{signals};
    service.Run();
    abandoned = service.abandoned_threads();
  }
  if (abandoned) {
    // A hung evaluation thread still runs: end here rather than run static destructors
    // under it. The participant is gone and the status disposed already.
    log->flush();
    std::fflush(nullptr);
    std::_Exit(0);
  }
  return 0;
}

}  // namespace

void AddServeCommand(CLI::App& app, Command& chosen) {
  auto serve = std::make_shared<ServeOptions>();
  WorkerOptions* options = &serve->service;
  TestFaults* faults = &serve->faults;
  options->threads = UsableCores();
  CLI::App* cmd = app.add_subcommand(
      "serve", "Evaluate genomes for coordinators over DDS until SIGINT/SIGTERM (the default command)");
  cmd->add_option("--threads", options->threads, "Evaluation threads (default: the usable cores)")
      ->envname("CGNP_THREADS")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  cmd->add_option("--capacity", options->capacity,
                  "Tasks per run it asks coordinators for at once (default 0: 32 x --threads)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--domain", options->domain, "DDS domain id")
      ->envname("CGNP_DOMAIN")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  cmd->add_option("--dds-config", options->dds_config,
                  "Cyclone DDS config file (default: CYCLONEDDS_URI, else configs/dds/loopback.xml)");
  cmd->add_option("--worker-id", options->worker_id, "This worker's id (default: host:pid:random hex)");
  // Test-only switches: hidden from --help.
  cmd->add_option("--test-crash-after", faults->crash_after, "Die (SIGKILL) when the N-th task arrives")
      ->check(CLI::Range(1, 1000000000))
      ->group("");
  cmd->add_option("--test-hang-after", faults->hang_after, "The N-th task's evaluation hangs forever")
      ->check(CLI::Range(1, 1000000000))
      ->group("");
  cmd->add_flag("--test-noop-evaluation", faults->noop_evaluation, "Fitness = sum of the genome, no simulation")
      ->group("");
  cmd->add_option("--test-cost-ms", faults->cost.mean_ms,
                  "With --test-noop-evaluation: each task sleeps a synthetic cost of this mean (ms)")
      ->check(CLI::Range(0.0, 600000.0))
      ->group("");
  cmd->add_option("--test-cost-sigma", faults->cost.sigma, "The synthetic cost's log-normal spread (0: fixed)")
      ->check(CLI::Range(0.0, 3.0))
      ->group("");
  cmd->add_flag("--test-wrong-fitness", faults->wrong_fitness, "Report every fitness + 1")->group("");
  cmd->add_flag("--test-fail-tasks", faults->fail_tasks, "Every task gives an error result")->group("");
  cmd->add_option("--test-fingerprint", options->fingerprint, "Advertise this build fingerprint")->group("");
  cmd->callback([serve, &chosen] {
    const TestFaults& f = serve->faults;
    if ((f.cost.mean_ms > 0 || f.cost.sigma > 0) && !f.noop_evaluation)
      throw CLI::ValidationError("--test-cost-ms, --test-cost-sigma", "only with --test-noop-evaluation");
    chosen = [serve] { return RunServe(*serve); };
  });
}

}  // namespace cgnp
