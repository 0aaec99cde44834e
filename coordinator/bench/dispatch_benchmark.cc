// cgnp-dispatch-bench: what dispatching over DDS costs, as ratios measured in one run (not
// timed tests: it fails only when results are wrong, never on a target).
//
//   1. Raw Cyclone DDS. The same samples the trainer sends, TaskBatch (13-gene genomes) and
//      ResultBatch, written by a participant of this process and echoed by another process
//      with its own participant (this binary with --echo: like a worker it answers all the
//      tasks it took at once in one ResultBatch, fitness = sum of the genome), on the
//      project's topics and QoS (common/dds/topics.cc) through the project's sample
//      conversions (common/dds/messages.cc). The round trip with one sample in flight (mean,
//      p50, p99) of 16 tasks and of 1 task, and the rate with as many samples of as many tasks
//      in flight as each measurement of part 2 has (capacity c per worker and batch_size b:
//      samples of min(c, b) tasks, workers x c / min(c, b) of them): its reference. With the
//      CPU time (user and kernel) and context switches per task of both processes.
//   2. Dispatch capacity. cgnp::DdsDispatcher::EvaluateAll with many tasks (20,000 genomes of
//      the Goal Defending template, 13 genes; 3 times, the median counts) against real worker
//      processes (2 x `cgnp-worker serve --threads 1 --test-noop-evaluation`), at the defaults
//      (dispatch.batch_size 16, worker capacity 32 x threads, the coordinator's window shrinking it for slow evaluations) and at one task per sample
//      (batch_size 1), then again with workers started with --capacity N (16 and 64 unless
//      told). Tasks per second, the tasks per sample actually sent, the CPU time per task in
//      this process (dispatcher and Cyclone's threads) and in the workers, context switches
//      per task, and the rate as a share of the raw rate with the same samples in flight.
//      Every result is checked (fitness = sum of the genome).
//   3. Efficiency (issue 15, "No DDS tax, under load too"). Real Goal Defending evaluations
//      (configs/smoke.textproto's template and configs/scenarios/goal_defending.textproto at
//      200 shots; 200 distinct random genomes drawn by cgnp::SimpleGa::InitialPopulation) on
//      2 local workers over DDS (1 thread each) against cgnp::InProcessEvaluator on 2
//      threads, the same genomes, in rounds A B B A over chunks of 100 genomes, so that a
//      drift in the machine's speed hits both alike. That is one repetition; 5 of them
//      (--efficiency-repetitions) on the quiet machine, then 5 beside a fixed competing load
//      (--competing-load N processes of this binary that only spin; 2 unless told, 0 for
//      none). Each repetition's ratios DDS / in-process of evaluations per second and
//      in-process / DDS of CPU per evaluation (user and system CPU of this process and of
//      every worker, from /proc), then their mean, sd and range against the 0.97 target. The
//      results must be bit-identical (fitness and every metric) over every round: otherwise
//      the program says so and exits 1.
//
// Every participant uses the loopback config (--dds-config, default configs/dds/
// loopback.xml of the source tree), passed on to every process started; the parts use DDS
// domains D .. D+3 (--domain D, default 210; all within 200..219). Worker and echo logs go
// to a temporary folder, kept and named when something fails. --quick makes every part tiny
// (for ctest's smoke run, a few seconds). A full run takes 3-5 minutes on two cores (part 3 most of it).
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "dds/dds_config.h"
#include "dds/entity.h"
#include "dds/messages.h"
#include "dds/topics.h"
#include "dds_dispatcher.h"
#include "optimizer/simple_ga.h"
#include "in_process_evaluator.h"
#include "local_workers.h"
#include "scenarios/scenario_config.h"
#include "scenarios/run_evaluator.h"
#include "training_config.h"
#include "util/child_process.h"
#include "util/input_error.h"
#include "util/random.h"
#include "util/thread_pool.h"

namespace cgnp {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

struct Options {
  bool quick = false;
  bool verbose = false;
  bool echo = false;               // internal: be the echo process of part 1
  std::string part = "all";        // all, raw, dispatch, efficiency
  int domain = 210;
  std::string dds_config;
  std::string worker_binary;
  std::string config;              // the training config whose template is used
  std::string scenario;            // the Goal Defending scenario of part 3
  int workers = 2;
  int worker_threads = 1;
  int tasks = 20000;
  int repetitions = 3;
  std::vector<int> capacities = {16, 64};
  int raw_round_trips = 3000;
  int genomes = 200;
  int shots = 200;
  int efficiency_repetitions = 5;   // of A B B A, per condition, in part 3
  int competing_load = 2;           // spinning processes beside part 3's second condition (0: none)
  bool spin = false;                // internal: be one of them
  std::uint64_t seed = 1;
};

std::string Thousands(double value) {
  const long long v = std::llround(value);
  std::string digits = std::to_string(v < 0 ? -v : v);
  for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3) digits.insert(i, ",");
  return (v < 0 ? "-" : "") + digits;
}

std::string Fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

// Columns padded to their widest cell; the first left-aligned, the others right-aligned.
class Table {
 public:
  explicit Table(std::vector<std::string> header) { rows_.push_back(std::move(header)); }
  void Add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  void Print() const {
    std::vector<size_t> width;
    for (const auto& row : rows_)
      for (size_t i = 0; i < row.size(); ++i) {
        if (width.size() <= i) width.push_back(0);
        width[i] = std::max(width[i], row[i].size());
      }
    for (size_t r = 0; r < rows_.size(); ++r) {
      std::string line = "  ";
      for (size_t i = 0; i < rows_[r].size(); ++i) {
        const std::string& cell = rows_[r][i];
        const std::string pad(width[i] - cell.size(), ' ');
        line += i == 0 ? cell + pad : pad + cell;
        if (i + 1 < rows_[r].size()) line += "  ";
      }
      std::printf("%s\n", line.c_str());
      if (r == 0) {
        size_t total = 0;
        for (size_t w : width) total += w + 2;
        std::printf("  %s\n", std::string(total - 2, '-').c_str());
      }
    }
    std::fflush(stdout);
  }

 private:
  std::vector<std::vector<std::string>> rows_;
};

// --- Processes ---------------------------------------------------------------------------

struct Cpu {
  double user = 0, sys = 0;
  double total() const { return user + sys; }
  Cpu operator-(const Cpu& o) const { return {user - o.user, sys - o.sys}; }
  Cpu operator*(double k) const { return {user * k, sys * k}; }
};

// "37.5 (62% sys)".
std::string CpuText(const Cpu& c) {
  return Fixed(c.total(), 1) + " (" + (c.total() > 0 ? Fixed(100 * c.sys / c.total(), 0) : "0") + "% sys)";
}

// A child process (stdout and stderr to `log`), sent SIGTERM when the benchmark dies
// (PR_SET_PDEATHSIG) and stopped (SIGTERM, then SIGKILL after 5 s) when the object goes.
class Child {
 public:
  Child(std::vector<std::string> args, const std::string& log)
      : log_(log), child_(args, ChildOptions{.stdout_path = log, .stderr_path = kSameAsStdout, .append = true,
                                             .die_with_parent = true}),
        pid_(child_.pid()) {}
  ~Child() { Stop(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  const std::string& log() const { return log_; }

  bool Running() { return child_.Running(); }

  // User and system CPU seconds of every thread so far (/proc/PID/stat).
  Cpu CpuSeconds() const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/stat");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t close = text.rfind(')');
    if (close == std::string::npos) return {};
    std::istringstream fields(text.substr(close + 2));
    std::string field;
    double utime = 0, stime = 0;
    for (int i = 3; fields >> field; ++i) {   // field 3 is the state
      if (i == 14) utime = std::stod(field);
      if (i == 15) {
        stime = std::stod(field);
        break;
      }
    }
    const double tick = static_cast<double>(::sysconf(_SC_CLK_TCK));
    return {utime / tick, stime / tick};
  }

  // Context switches (voluntary and not) of its threads alive now (/proc/PID/task/*/status).
  double Switches() const {
    double n = 0;
    std::error_code ec;
    for (const auto& task : std::filesystem::directory_iterator("/proc/" + std::to_string(pid_) + "/task", ec)) {
      std::ifstream in(task.path() / "status");
      std::string line;
      while (std::getline(in, line))
        if (line.starts_with("voluntary_ctxt_switches:") || line.starts_with("nonvoluntary_ctxt_switches:"))
          n += std::stod(line.substr(line.find(':') + 1));
    }
    return n;
  }

  void Stop() {
    if (Running()) child_.Stop(Clock::now() + 5s);
  }

 private:
  std::string log_;
  ChildProcess child_;
  pid_t pid_;
};

// The first three fields of /proc/loadavg.
std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

std::string SelfBinary() {
  return std::filesystem::read_symlink("/proc/self/exe").string();
}

// Context switches (voluntary and not) of every thread of this process so far.
double SelfSwitches() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_nvcsw + usage.ru_nivcsw);
}

Cpu SelfCpuSeconds() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec / 1e6; };
  return {s(usage.ru_utime), s(usage.ru_stime)};
}

// The worker processes of one part.
class Workers {
 public:
  Workers(const Options& o, const std::string& log_dir, int domain, bool noop, int capacity) {
    for (int i = 0; i < o.workers; ++i) {
      std::vector<std::string> args = {o.worker_binary, "serve", "--threads", std::to_string(o.worker_threads),
                                       "--domain", std::to_string(domain), "--dds-config", o.dds_config};
      if (noop) args.push_back("--test-noop-evaluation");
      if (capacity > 0) args.insert(args.end(), {"--capacity", std::to_string(capacity)});
      const std::string log = log_dir + "/worker-d" + std::to_string(domain) + "-c" + std::to_string(capacity) +
                              "-" + std::to_string(i) + ".log";
      children_.push_back(std::make_unique<Child>(args, log));
    }
  }
  Cpu CpuSeconds() const {
    Cpu s;
    for (const auto& c : children_) {
      const Cpu one = c->CpuSeconds();
      s.user += one.user;
      s.sys += one.sys;
    }
    return s;
  }
  double Switches() const {
    double n = 0;
    for (const auto& c : children_) n += c->Switches();
    return n;
  }
  void CheckRunning() {
    for (const auto& c : children_)
      if (!c->Running()) throw std::runtime_error("a worker (pid " + std::to_string(c->pid()) + ") exited; see " + c->log());
  }

 private:
  std::vector<std::unique_ptr<Child>> children_;
};

// --- The echo process of part 1 ----------------------------------------------------------

int RunEcho(const Options& o) {
  dds::SelectDdsConfig(o.dds_config);
  using dds::TopicKind;
  const dds::Entity participant = dds::CreateParticipant(o.domain);
  const dds_entity_t p = participant.get();
  const dds::Entity task_topic = dds::CreateTopic(p, TopicKind::kTasks);
  const dds::Entity result_topic = dds::CreateTopic(p, TopicKind::kResults);
  const dds::Entity reader = dds::CreateReader(p, task_topic.get(), TopicKind::kTasks);
  const dds::Entity writer = dds::CreateWriter(p, result_topic.get(), TopicKind::kResults);
  const dds::Entity waitset(dds::Check(dds_create_waitset(p), "creating a waitset"));
  const dds::Entity condition(dds::Check(dds_create_readcondition(reader.get(), DDS_ANY_STATE), "condition"));
  dds::Check(dds_waitset_attach(waitset.get(), condition.get(), 0), "attaching");
  const pid_t parent = ::getppid();
  std::fprintf(stderr, "echo on domain %d\n", o.domain);
  while (::getppid() == parent) {
    dds_waitset_wait(waitset.get(), nullptr, 0, DDS_MSECS(200));
    // Like a worker (WorkerService::FlushResults): the answers to every task taken at once
    // go out together, at most 256 to a sample.
    dds::ResultBatchMsg out{"", "echo", {}};
    for (const dds::TaskBatchMsg& batch : dds::TakeTaskBatches(reader.get())) {
      out.run_id = batch.run_id;
      for (const dds::TaskMsg& t : batch.tasks) {
        dds::ResultMsg r;
        r.task_id = t.task_id;
        r.ok = true;
        r.fitness = std::accumulate(t.genome.begin(), t.genome.end(), 0.0);
        out.results.push_back(std::move(r));
        if (out.results.size() == 256) {
          dds::Write(writer.get(), out);
          out.results.clear();
        }
      }
    }
    if (!out.results.empty()) dds::Write(writer.get(), out);
  }
  return 0;
}

// --- Part 1: raw Cyclone DDS -------------------------------------------------------------

struct RawRow {
  int batch = 0;    // tasks per sample
  int window = 1;   // samples in flight
  int samples = 0;
  double mean_us = 0, p50_us = 0, p99_us = 0;
  double tasks_per_s = 0;
  Cpu cpu;               // per task, us: this process and the echo
  double switches = 0;   // context switches per task, both processes
};

class RawClient {
 public:
  RawClient(int domain, const std::vector<Genome>& genomes, Child& echo) : genomes_(genomes), echo_(echo) {
    using dds::TopicKind;
    participant_ = dds::CreateParticipant(domain);
    const dds_entity_t p = participant_.get();
    task_topic_ = dds::CreateTopic(p, TopicKind::kTasks);
    result_topic_ = dds::CreateTopic(p, TopicKind::kResults);
    writer_ = dds::CreateWriter(p, task_topic_.get(), TopicKind::kTasks);
    reader_ = dds::CreateReader(p, result_topic_.get(), TopicKind::kResults);
    waitset_ = dds::Entity(dds::Check(dds_create_waitset(p), "creating a waitset"));
    condition_ = dds::Entity(dds::Check(dds_create_readcondition(reader_.get(), DDS_ANY_STATE), "condition"));
    dds::Check(dds_waitset_attach(waitset_.get(), condition_.get(), 0), "attaching");
  }

  // Pings until the echo answers (both directions matched), then drains.
  void Connect() {
    const auto deadline = Clock::now() + 30s;
    for (;;) {
      if (!echo_.Running()) throw std::runtime_error("the echo process exited; see " + echo_.log());
      if (Clock::now() > deadline) throw std::runtime_error("the echo process did not answer in 30 s; see " + echo_.log());
      Send(1);
      const auto until = Clock::now() + 200ms;
      bool answered = false;
      while (!answered && Clock::now() < until) {
        dds_waitset_wait(waitset_.get(), nullptr, 0, DDS_MSECS(20));
        answered = !dds::TakeResultBatches(reader_.get()).empty();
      }
      if (answered) break;
    }
    std::this_thread::sleep_for(100ms);
    dds::TakeResultBatches(reader_.get());
  }

  // One sample in flight at a time; `n` round trips of `batch` tasks.
  RawRow RoundTrips(int batch, int n) {
    RoundTripsOnce(batch, std::max(50, n / 10), nullptr);   // warm-up
    std::vector<double> us;
    const Usage before = Now();
    RoundTripsOnce(batch, n, &us);
    RawRow row;
    Cost(before, static_cast<double>(n) * batch, row);
    std::sort(us.begin(), us.end());
    row.batch = batch;
    row.samples = n;
    row.mean_us = std::accumulate(us.begin(), us.end(), 0.0) / us.size();
    row.p50_us = us[us.size() / 2];
    row.p99_us = us[std::min(us.size() - 1, us.size() * 99 / 100)];
    row.tasks_per_s = batch / (row.mean_us * 1e-6);
    return row;
  }

  // `window` samples in flight: a new one for every answer; `n` samples in all.
  RawRow Pipelined(int batch, int window, int n) {
    PipelinedOnce(batch, window, std::max(50, n / 10));   // warm-up
    const Usage before = Now();
    const double s = PipelinedOnce(batch, window, n);
    RawRow row;
    Cost(before, static_cast<double>(n) * batch, row);
    row.batch = batch;
    row.window = window;
    row.samples = n;
    row.mean_us = s / n * 1e6 * window;   // time each sample spent in flight, on average
    row.tasks_per_s = static_cast<double>(n) * batch / s;
    return row;
  }

 private:
  struct Usage {
    Cpu cpu;
    double switches = 0;
  };
  Usage Now() const {
    const Cpu self = SelfCpuSeconds(), echo = echo_.CpuSeconds();
    return {{self.user + echo.user, self.sys + echo.sys}, SelfSwitches() + echo_.Switches()};
  }
  void Cost(const Usage& before, double tasks, RawRow& row) const {
    const Usage after = Now();
    row.cpu = (after.cpu - before.cpu) * (1e6 / tasks);
    row.switches = (after.switches - before.switches) / tasks;
  }

  void Send(int batch) {
    dds::TaskBatchMsg msg{"echo", "raw", 1, {}};
    msg.tasks.reserve(batch);
    for (int i = 0; i < batch; ++i) {
      const std::uint64_t id = next_id_++;
      msg.tasks.push_back(dds::TaskMsg{id, genomes_[id % genomes_.size()]});
    }
    dds::Write(writer_.get(), msg);
  }

  // Waits for answers; returns the number of results taken and checks them.
  int Receive() {
    dds_waitset_wait(waitset_.get(), nullptr, 0, DDS_SECS(5));
    int results = 0;
    for (const dds::ResultBatchMsg& b : dds::TakeResultBatches(reader_.get())) {
      results += static_cast<int>(b.results.size());
      for (const dds::ResultMsg& r : b.results) {
        const Genome& g = genomes_[r.task_id % genomes_.size()];
        if (!r.ok || r.fitness != std::accumulate(g.begin(), g.end(), 0.0))
          throw std::runtime_error("raw DDS: the echo's result for task " + std::to_string(r.task_id) + " is wrong");
      }
    }
    return results;
  }

  void RoundTripsOnce(int batch, int n, std::vector<double>* us) {
    for (int i = 0; i < n; ++i) {
      const auto start = Clock::now();
      Send(batch);
      int got = 0;
      const auto deadline = start + 10s;
      while (got < batch) {
        got += Receive();
        if (got < batch && Clock::now() > deadline) throw std::runtime_error("raw DDS: no answer in 10 s");
      }
      if (us) us->push_back(Seconds(Clock::now() - start) * 1e6);
    }
  }

  // `n` samples of `batch` tasks, a new one whenever at most window - 1 samples' worth of
  // tasks are unanswered (the dispatcher's flow control: capacity counts tasks).
  double PipelinedOnce(int batch, int window, int n) {
    const auto start = Clock::now();
    long sent = 0, answered = 0;   // tasks
    const long total = static_cast<long>(n) * batch;
    auto last = Clock::now();
    while (answered < total) {
      while (sent < total && sent - answered <= static_cast<long>(window - 1) * batch) Send(batch), sent += batch;
      const int got = Receive();
      answered += got;
      if (got > 0) last = Clock::now();
      else if (Clock::now() - last > 10s) throw std::runtime_error("raw DDS: no answer in 10 s");
    }
    return Seconds(Clock::now() - start);
  }

  const std::vector<Genome>& genomes_;
  Child& echo_;
  std::uint64_t next_id_ = 1;
  dds::Entity participant_, task_topic_, result_topic_, writer_, reader_, waitset_, condition_;
};

// --- Shared set-up -----------------------------------------------------------------------

struct Setup {
  TrainingPlan plan;            // configs/smoke.textproto
  std::vector<GeneInfo> genes;  // of its template
};

Setup LoadSetup(const Options& o) {
  Setup s;
  s.plan = LoadTrainingPlan(o.config, "", std::nullopt);
  const RunEvaluator evaluator(s.plan.definition);
  s.genes = ListGenes(evaluator.network_template());
  return s;
}

// `n` genomes of the first populations of the plan's GA (its resolved settings, population n).
std::vector<Genome> DrawGenomes(const Setup& setup, int n, std::uint64_t seed, bool distinct) {
  const pb::GaSettings& settings = setup.plan.config.ga();
  SimpleGa ga(setup.genes, GaParameters{n, settings.p_crossover(), settings.p_mutation(), settings.elitism()});
  Random random(seed);
  std::vector<Genome> out;
  std::set<Genome> seen;
  while (static_cast<int>(out.size()) < n) {
    for (Genome& g : ga.InitialPopulation(random)) {
      if (static_cast<int>(out.size()) >= n) break;
      if (distinct && !seen.insert(g).second) continue;
      out.push_back(std::move(g));
    }
  }
  return out;
}

std::vector<EvaluationTask> Tasks(const std::vector<Genome>& genomes, std::uint64_t& next_id, size_t n) {
  std::vector<EvaluationTask> tasks;
  tasks.reserve(n);
  for (size_t i = 0; i < n; ++i) tasks.push_back(EvaluationTask{next_id++, genomes[i % genomes.size()]});
  return tasks;
}

// Evaluates small batches until every worker has taken part and learned the run.
void WarmUp(DdsDispatcher& dispatcher, Workers& workers, int expected, const std::vector<Genome>& genomes,
            std::uint64_t& next_id, size_t batch) {
  const auto deadline = Clock::now() + 60s;
  for (;;) {
    workers.CheckRunning();
    dispatcher.EvaluateAll(Tasks(genomes, next_id, batch));
    if (dispatcher.workers_seen() >= expected) break;
    if (Clock::now() > deadline)
      throw std::runtime_error("only " + std::to_string(dispatcher.workers_seen()) + " of " + std::to_string(expected) +
                               " workers took part within 60 s");
    std::this_thread::sleep_for(50ms);
  }
  dispatcher.EvaluateAll(Tasks(genomes, next_id, batch));   // every worker has the definition now
}

// --- Part 2: dispatch capacity -----------------------------------------------------------

struct DispatchRow {
  int capacity = 0;            // per worker
  bool default_capacity = false;
  int batch_size = 0;
  std::vector<double> rates;   // tasks/s of each repetition
  double tasks_per_s = 0;      // their median
  double tasks_per_sample = 0;
  std::uint64_t samples = 0;   // per repetition
  Cpu coordinator_cpu, worker_cpu;   // per task, us
  double switches = 0;         // context switches per task, this process and the workers
  std::uint64_t reassignments = 0;
};

std::vector<DispatchRow> RunDispatchSet(const Options& o, const Setup& setup, const std::vector<Genome>& genomes,
                                        const std::string& log_dir, int domain, int capacity) {
  Workers workers(o, log_dir, domain, /*noop=*/true, capacity);
  const dds::Entity participant = dds::CreateParticipant(domain);
  std::vector<DispatchRow> rows;
  std::uint64_t next_id = 1;
  for (const int batch_size : {0, 1}) {   // 0: the config's (default 16)
    pb::DispatchSettings settings = setup.plan.config.dispatch();
    if (batch_size > 0) settings.set_batch_size(batch_size);
    settings.set_no_worker_timeout_s(30);
    DdsDispatcher dispatcher(participant.get(), setup.plan.definition, settings, nullptr);
    WarmUp(dispatcher, workers, o.workers, genomes, next_id, 256);
    DispatchRow row;
    row.capacity = dds::TaskCapacity(capacity, o.worker_threads);
    row.default_capacity = capacity == 0;
    row.batch_size = static_cast<int>(settings.batch_size());
    const nlohmann::json before = dispatcher.Counters();
    const Cpu cpu0 = SelfCpuSeconds(), wcpu0 = workers.CpuSeconds();
    const double switches0 = SelfSwitches() + workers.Switches();
    for (int rep = 0; rep < o.repetitions; ++rep) {
      const std::vector<EvaluationTask> tasks = Tasks(genomes, next_id, o.tasks);
      const auto start = Clock::now();
      const std::vector<TaskResult> results = dispatcher.EvaluateAll(tasks);
      row.rates.push_back(tasks.size() / Seconds(Clock::now() - start));
      for (size_t i = 0; i < tasks.size(); ++i) {
        const double expected = std::accumulate(tasks[i].genome.begin(), tasks[i].genome.end(), 0.0);
        if (!results[i].ok || results[i].fitness != expected)
          throw std::runtime_error("dispatch: task " + std::to_string(tasks[i].task_id) + " came back wrong (" +
                                   (results[i].ok ? "fitness " + std::to_string(results[i].fitness) : results[i].error) +
                                   ")");
      }
    }
    // CPU and switches include the checks above (well under 1 us a task).
    const double n = static_cast<double>(o.tasks) * o.repetitions;
    const Cpu cpu = SelfCpuSeconds() - cpu0, wcpu = workers.CpuSeconds() - wcpu0;
    row.switches = (SelfSwitches() + workers.Switches() - switches0) / n;
    workers.CheckRunning();
    const nlohmann::json after = dispatcher.Counters();
    std::vector<double> sorted = row.rates;
    std::sort(sorted.begin(), sorted.end());
    row.tasks_per_s = sorted[sorted.size() / 2];
    const std::uint64_t batches = after["batches_sent"].get<std::uint64_t>() - before["batches_sent"].get<std::uint64_t>();
    const std::uint64_t sent = after["tasks_sent"].get<std::uint64_t>() - before["tasks_sent"].get<std::uint64_t>();
    row.samples = batches / o.repetitions;
    row.tasks_per_sample = batches ? static_cast<double>(sent) / batches : 0;
    row.coordinator_cpu = cpu * (1e6 / n);
    row.worker_cpu = wcpu * (1e6 / n);
    row.reassignments = after["reassignments"].get<std::uint64_t>() - before["reassignments"].get<std::uint64_t>();
    rows.push_back(row);
  }
  return rows;
}

// --- Part 3: efficiency ------------------------------------------------------------------

bool SameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// "" when identical, else what differs first.
std::string Compare(const std::vector<TaskResult>& a, const std::vector<TaskResult>& b, size_t& values) {
  values = 0;
  if (a.size() != b.size()) return "different numbers of results";
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string where = "genome " + std::to_string(i) + ": ";
    if (!a[i].ok || !b[i].ok) return where + "an evaluation failed: " + a[i].error + b[i].error;
    if (!SameBits(a[i].fitness, b[i].fitness))
      return where + "fitness " + Fixed(a[i].fitness, 17) + " vs " + Fixed(b[i].fitness, 17);
    ++values;
    if (a[i].metrics.size() != b[i].metrics.size()) return where + "different metrics";
    for (const auto& [name, value] : a[i].metrics) {
      const auto it = b[i].metrics.find(name);
      if (it == b[i].metrics.end()) return where + "metric " + name + " missing";
      if (!SameBits(value, it->second)) return where + "metric " + name + ": " + Fixed(value, 17) + " vs " + Fixed(it->second, 17);
      ++values;
    }
  }
  return "";
}

// One repetition: every genome in rounds A B B A (A in-process, B over DDS) over chunks of
// 100 genomes (about a GA generation: 120 by default), so that a burst of load from other
// processes hits few rounds, and both kinds alike. Index 0 is in-process, 1 DDS.
struct Repetition {
  double seconds[2] = {0, 0};   // wall clock
  double cpu[2] = {0, 0};       // this process and the workers, user + system
  double busy[2] = {0, 0};      // evaluation threads' own timing
  std::string difference;       // "" when every round's results equal the first's
  size_t compared = 0;          // values compared per round
};

Repetition RunRepetition(DdsDispatcher& dispatcher, InProcessEvaluator& in_process, Workers& workers,
                         const std::vector<Genome>& genomes, std::uint64_t& next_id) {
  const size_t chunk = std::min<size_t>(100, genomes.size());
  constexpr bool kOrder[4] = {false, true, true, false};
  std::vector<std::vector<TaskResult>> results(4, std::vector<TaskResult>(genomes.size()));
  Repetition rep;
  for (size_t first = 0; first < genomes.size(); first += chunk) {
    const size_t last = std::min(genomes.size(), first + chunk);
    const std::vector<Genome> part(genomes.begin() + first, genomes.begin() + last);
    for (int round = 0; round < 4; ++round) {
      const bool dds_round = kOrder[round];
      const std::vector<EvaluationTask> tasks = Tasks(part, next_id, part.size());
      const Cpu cpu0 = SelfCpuSeconds(), wcpu0 = workers.CpuSeconds();
      const auto start = Clock::now();
      std::vector<TaskResult> r = dds_round ? dispatcher.EvaluateAll(tasks) : in_process.EvaluateAll(tasks);
      rep.seconds[dds_round] += Seconds(Clock::now() - start);
      rep.cpu[dds_round] += (SelfCpuSeconds() - cpu0).total() + (workers.CpuSeconds() - wcpu0).total();
      if (dds_round) workers.CheckRunning();
      for (const TaskResult& t : r) rep.busy[dds_round] += t.seconds;
      std::move(r.begin(), r.end(), results[round].begin() + first);
    }
  }
  for (int round = 1; round < 4 && rep.difference.empty(); ++round) {
    rep.difference = Compare(results[0], results[round], rep.compared);
    if (!rep.difference.empty())
      rep.difference = std::string(kOrder[round] ? "over DDS" : "in-process, again") + " (round " +
                       std::to_string(round + 1) + " of A B B A): " + rep.difference;
  }
  return rep;
}

// Processes that only spin (this binary with --spin), the fixed competing load of part 3.
std::vector<std::unique_ptr<Child>> StartSpinners(int n, const std::string& log_dir) {
  std::vector<std::unique_ptr<Child>> spinners;
  for (int i = 0; i < n; ++i)
    spinners.push_back(std::make_unique<Child>(std::vector<std::string>{SelfBinary(), "--spin"},
                                               log_dir + "/spinner-" + std::to_string(i) + ".log"));
  return spinners;
}

[[noreturn]] int RunSpin() {
  volatile std::uint64_t n = 0;
  for (;;) n = n + 1;   // until SIGTERM
}

struct Spread {
  double mean = 0, sd = 0, min = 0, max = 0;
};

Spread SpreadOf(const std::vector<double>& v) {
  Spread s{0, 0, *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end())};
  for (double x : v) s.mean += x / v.size();
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(s.sd / (v.size() - 1)) : 0;
  return s;
}

std::string SpreadText(const Spread& s) {
  return Fixed(s.mean, 3) + " +- " + Fixed(s.sd, 3) + " (" + Fixed(s.min, 3) + "-" + Fixed(s.max, 3) + ")";
}

// The repetitions of one condition (`spinners` competing processes), a row each, then the
// two ratios' spread against the 0.97 target. False when results differed.
bool RunCondition(const Options& o, int spinners, const std::string& log_dir, DdsDispatcher& dispatcher,
                  InProcessEvaluator& in_process, Workers& workers, const std::vector<Genome>& genomes,
                  std::uint64_t& next_id) {
  const auto load = StartSpinners(spinners, log_dir);
  if (spinners > 0) std::this_thread::sleep_for(1s);   // let them take their share first
  std::printf("  %s: %d repetitions of A B B A over %zu genomes (load average %s)\n",
              spinners ? (std::to_string(spinners) + " spinning processes beside").c_str() : "quiet",
              o.efficiency_repetitions, genomes.size(), LoadAverage().c_str());
  Table t({"repetition", "in-process s", "DDS s", "evaluations/s DDS / in-process", "CPU/evaluation in-process / DDS",
           "CPU ms/evaluation in-process", "DDS", "cores used in-process", "DDS"});
  std::vector<double> rate_ratios, cpu_ratios;
  const double n = 2.0 * genomes.size();
  for (int r = 0; r < o.efficiency_repetitions; ++r) {
    const Repetition rep = RunRepetition(dispatcher, in_process, workers, genomes, next_id);
    if (!rep.difference.empty()) {
      std::printf("  RESULTS DIFFER between in-process and DDS: %s\n", rep.difference.c_str());
      return false;
    }
    rate_ratios.push_back(rep.seconds[0] / rep.seconds[1]);
    cpu_ratios.push_back(rep.cpu[0] / rep.cpu[1]);
    t.Add({std::to_string(r + 1), Fixed(rep.seconds[0], 3), Fixed(rep.seconds[1], 3), Fixed(rate_ratios.back(), 3),
           Fixed(cpu_ratios.back(), 3), Fixed(1e3 * rep.cpu[0] / n, 2), Fixed(1e3 * rep.cpu[1] / n, 2),
           Fixed(rep.cpu[0] / rep.seconds[0], 2), Fixed(rep.cpu[1] / rep.seconds[1], 2)});
    if (r == 0)
      std::printf("  (results bit-identical in all 4 rounds of every repetition: %zu genomes, %zu values each)\n",
                  genomes.size(), rep.compared);
  }
  t.Print();
  const Spread rate = SpreadOf(rate_ratios), cpu = SpreadOf(cpu_ratios);
  auto verdict = [](const Spread& s) { return s.mean >= 0.97 ? "met" : "MISSED"; };
  std::printf("  evaluations/s, DDS / in-process: %s; target >= 0.97: %s\n", SpreadText(rate).c_str(), verdict(rate));
  std::printf("  CPU per evaluation, in-process / DDS (coordinator and workers): %s; target >= 0.97: %s\n\n",
              SpreadText(cpu).c_str(), verdict(cpu));
  return true;
}

// Part 3: Goal Defending evaluations over DDS against in-process, quiet and beside a fixed
// competing load. False when results differed.
bool RunEfficiency(const Options& o, const Setup& setup, const std::string& log_dir) {
  TrainingPlan plan = setup.plan;
  pb::Scenario scenario = LoadScenario(o.scenario);
  if (!scenario.has_goal_defending()) throw InputError(o.scenario + ": not a Goal Defending scenario");
  scenario.mutable_goal_defending()->set_shots(o.shots);
  *plan.definition.mutable_scenario() = ResolveScenario(scenario, o.scenario);
  const std::vector<Genome> genomes = DrawGenomes(setup, o.genomes, o.seed + 1, true);
  std::printf("3. Efficiency: %d distinct random genomes, Goal Defending at %d shots (%s, %s); %d workers x 1 thread "
              "over DDS against 2 in-process threads\n",
              o.genomes, o.shots, std::filesystem::path(o.config).filename().c_str(),
              std::filesystem::path(o.scenario).filename().c_str(), o.workers);
  const int domain = o.domain + 3;
  Options wo = o;
  wo.worker_threads = 1;
  Workers workers(wo, log_dir, domain, /*noop=*/false, 0);
  const dds::Entity participant = dds::CreateParticipant(domain);
  pb::DispatchSettings settings = plan.config.dispatch();
  settings.set_no_worker_timeout_s(30);
  DdsDispatcher dispatcher(participant.get(), plan.definition, settings, nullptr);
  InProcessEvaluator in_process(plan.definition, 2, settings.max_task_failures(), nullptr);
  std::uint64_t next_id = 1;
  const std::vector<Genome> warm = DrawGenomes(setup, 4, o.seed + 2, true);   // other genomes through both
  WarmUp(dispatcher, workers, o.workers, warm, next_id, warm.size());
  in_process.EvaluateAll(Tasks(warm, next_id, warm.size()));
  std::vector<int> conditions = {0};
  if (o.competing_load > 0) conditions.push_back(o.competing_load);
  for (const int spinners : conditions)
    if (!RunCondition(o, spinners, log_dir, dispatcher, in_process, workers, genomes, next_id)) return false;
  return true;
}

}  // namespace

int RunBenchmark(Options o) {
  if (o.quick) {
    o.tasks = 2000;
    o.repetitions = 1;
    o.raw_round_trips = 200;
    o.genomes = 8;
    o.shots = 20;
    o.efficiency_repetitions = 1;
    o.competing_load = 0;
  }
  if (o.domain < 200 || o.domain + 3 > 219) throw InputError("--domain: D .. D+3 must lie within 200..219");
  if (!std::filesystem::exists(o.dds_config)) throw InputError(o.dds_config + ": --dds-config: no such file");
  if (!std::filesystem::exists(o.worker_binary)) throw InputError(o.worker_binary + ": --worker-binary: no such file");
  spdlog::set_level(o.verbose ? spdlog::level::info : spdlog::level::warn);
  const std::string config_line = dds::SelectDdsConfig(o.dds_config);
  char dir_template[] = "/tmp/cgnp-dispatch-bench.XXXXXX";
  if (!::mkdtemp(dir_template)) throw std::runtime_error("mkdtemp failed");
  const std::string log_dir = dir_template;
  bool keep_logs = false;
  struct LogDir {
    const std::string& dir;
    bool& keep;
    ~LogDir() {
      if (keep) std::fprintf(stderr, "logs kept in %s\n", dir.c_str());
      else std::filesystem::remove_all(dir);
    }
  } log_dir_guard{log_dir, keep_logs};

  try {
    const bool all = o.part == "all";
    const Setup setup = LoadSetup(o);
    std::printf("cgnp-dispatch-bench%s: %d usable cores; %s; DDS domains %d..%d\n", o.quick ? " --quick" : "",
                UsableCores(), config_line.c_str(), o.domain, o.domain + 3);
    std::printf("template %s: %zu genes; load average before: %s\n\n", setup.plan.definition.network().name().c_str(),
                setup.genes.size(), LoadAverage().c_str());
    const std::vector<Genome> task_genomes = DrawGenomes(setup, std::min(o.tasks, 20000), o.seed, false);

    // Part 1. Beside the round trips of single samples, the rates with as many samples of
    // as many tasks in flight as each dispatch measurement of part 2 has: capacity c per
    // worker and batch_size b give samples of min(c, b) tasks, workers x c / min(c, b) of
    // them in flight.
    std::vector<RawRow> raw;
    auto in_flight = [&](int capacity, int batch_size) {
      const int per_sample = std::min(capacity, batch_size);
      return std::pair<int, int>{per_sample, std::max(1, o.workers * capacity / per_sample)};
    };
    std::vector<int> capacities = {2 * o.worker_threads};
    capacities.insert(capacities.end(), o.capacities.begin(), o.capacities.end());
    const int default_batch = static_cast<int>(setup.plan.config.dispatch().batch_size());
    if (all || o.part == "raw" || o.part == "dispatch") {
      std::printf("1. Raw Cyclone DDS: TaskBatch -> echo process (own participant) -> ResultBatch, %zu genes a task\n",
                  setup.genes.size());
      Child echo({SelfBinary(), "--echo", "--domain", std::to_string(o.domain), "--dds-config", o.dds_config},
                 log_dir + "/echo.log");
      RawClient client(o.domain, task_genomes, echo);
      client.Connect();
      std::set<std::pair<int, int>, std::greater<>> pipelined;   // (tasks per sample, samples in flight)
      for (const int c : capacities)
        for (const int b : {default_batch, 1}) pipelined.insert(in_flight(c, b));
      for (const int batch : {default_batch, 1}) {
        raw.push_back(client.RoundTrips(batch, o.raw_round_trips));
        for (const auto& [per_sample, window] : pipelined)
          if (per_sample == batch) raw.push_back(client.Pipelined(batch, window, std::max(o.raw_round_trips * 2, window * 20)));
      }
      for (const auto& [per_sample, window] : pipelined)
        if (per_sample != default_batch && per_sample != 1)
          raw.push_back(client.Pipelined(per_sample, window, std::max(o.raw_round_trips * 2, window * 20)));
      Table t({"tasks/sample", "samples in flight", "samples", "round trip us: mean", "p50", "p99", "tasks/s",
               "CPU us/task, both sides", "ctx switches/task"});
      for (const RawRow& r : raw)
        t.Add({std::to_string(r.batch), std::to_string(r.window), Thousands(r.samples), Fixed(r.mean_us, 1),
               r.window == 1 ? Fixed(r.p50_us, 1) : "-", r.window == 1 ? Fixed(r.p99_us, 1) : "-",
               Thousands(r.tasks_per_s), CpuText(r.cpu), Fixed(r.switches, 2)});
      t.Print();
      std::printf("  (with several samples in flight, the round trip is the mean time a sample spends in flight)\n\n");
    }
    auto raw_rate = [&](std::pair<int, int> key) {
      for (const RawRow& r : raw)
        if (r.batch == key.first && r.window == key.second) return r.tasks_per_s;
      return 0.0;
    };

    // Part 2.
    if (all || o.part == "dispatch") {
      std::printf("2. Dispatch capacity: DdsDispatcher::EvaluateAll(%s tasks), %d times each (the median counts), on %d\n"
                  "   workers (cgnp-worker serve --threads %d --test-noop-evaluation)\n",
                  Thousands(o.tasks).c_str(), o.repetitions, o.workers, o.worker_threads);
      std::vector<DispatchRow> rows = RunDispatchSet(o, setup, task_genomes, log_dir, o.domain + 1, 0);
      for (int capacity : o.capacities)
        for (const DispatchRow& r : RunDispatchSet(o, setup, task_genomes, log_dir, o.domain + 2, capacity))
          rows.push_back(r);
      Table t({"worker capacity", "batch_size", "tasks/s", "(min - max)", "tasks/sample", "samples", "reassigned",
               "coordinator CPU us/task", "workers CPU us/task", "ctx switches/task", "of raw, same in flight"});
      for (const DispatchRow& r : rows) {
        const auto key = in_flight(r.capacity, r.batch_size);
        const double ref = raw_rate(key);
        const std::string capacity_source =
            r.default_capacity ? " (default, " + std::to_string(dds::kTaskCapacityPerThread) + " x threads)"
                               : " (--capacity)";
        t.Add({std::to_string(r.capacity) + capacity_source,
               std::to_string(r.batch_size) + (r.batch_size == static_cast<int>(setup.plan.config.dispatch().batch_size())
                                                   ? " (default)" : ""),
               Thousands(r.tasks_per_s),
               "(" + Thousands(*std::min_element(r.rates.begin(), r.rates.end())) + " - " +
                   Thousands(*std::max_element(r.rates.begin(), r.rates.end())) + ")",
               Fixed(r.tasks_per_sample, 2), Thousands(static_cast<double>(r.samples)),
               std::to_string(r.reassignments), CpuText(r.coordinator_cpu), CpuText(r.worker_cpu), Fixed(r.switches, 1),
               ref > 0 ? Fixed(100 * r.tasks_per_s / ref, 1) + "% (" + std::to_string(key.second) + " x " +
                             std::to_string(key.first) + ")"
                       : "-"});
      }
      t.Print();
      const DispatchRow& defaults = rows.front();
      const bool met = defaults.tasks_per_s >= 50000;
      std::printf("  target >= 50,000 tasks/s at the defaults: %s (%s tasks/s)\n", met ? "met" : "MISSED",
                  Thousands(defaults.tasks_per_s).c_str());
      if (!met) {
        const Cpu per_task{defaults.coordinator_cpu.user + defaults.worker_cpu.user,
                           defaults.coordinator_cpu.sys + defaults.worker_cpu.sys};
        std::printf("  at the default capacity of %d tasks per worker a sample carries %.2f tasks, not %d; each task then\n"
                    "  costs %.1f us of CPU (coordinator and workers, %.0f%% of it in the kernel: sending, receiving and\n"
                    "  waking threads per sample), so %d cores dispatch at most ~%s tasks/s;\n",
                    defaults.capacity, defaults.tasks_per_sample, defaults.batch_size, per_task.total(),
                    100 * per_task.sys / per_task.total(), UsableCores(),
                    Thousands(UsableCores() * 1e6 / per_task.total()).c_str());
        std::string with;
        for (const DispatchRow& r : rows)
          if (!r.default_capacity && r.batch_size == defaults.batch_size)
            with += std::string(with.empty() ? "" : ",") + "\n    --capacity " + std::to_string(r.capacity) + ": " +
                    Thousands(r.tasks_per_s) + " tasks/s (" + (r.tasks_per_s >= 50000 ? "target met" : "short") + ")";
        std::printf("  with workers started with%s\n", with.empty() ? " a larger --capacity N" : with.c_str());
      }
      std::printf("\n");
    }

    // Part 3.
    bool differ = false;
    if (all || o.part == "efficiency") differ = !RunEfficiency(o, setup, log_dir);
    // Targets are reported, never enforced: a benchmark measures, ctest's smoke run only checks it runs.
    std::printf("load average after: %s (other processes running at the same time skew every figure)\n",
                LoadAverage().c_str());
    if (differ) {
      keep_logs = true;
      std::fflush(stdout);
      std::fprintf(stderr, "cgnp-dispatch-bench: FAILED: results differ\n");
      return 1;
    }
    return 0;
  } catch (...) {
    keep_logs = true;
    throw;
  }
}

}  // namespace cgnp

int main(int argc, char** argv) {
  cgnp::Options o;
  o.dds_config = std::string(CGNP_SOURCE_DIR) + "/configs/dds/loopback.xml";
  o.config = std::string(CGNP_SOURCE_DIR) + "/configs/smoke.textproto";
  o.scenario = std::string(CGNP_SOURCE_DIR) + "/configs/scenarios/goal_defending.textproto";
  o.worker_binary = cgnp::LocalWorkers::DefaultBinary();
  CLI::App app{"cgnp-dispatch-bench: dispatch over DDS against raw DDS, and DDS against in-process evaluation"};
  app.add_flag("--quick", o.quick, "Tiny sizes: only that it runs (ctest's smoke run)");
  app.add_option("--part", o.part, "all, raw, dispatch (raw too, for its ratios) or efficiency")
      ->check(CLI::IsMember({"all", "raw", "dispatch", "efficiency"}))
      ->capture_default_str();
  app.add_option("--domain", o.domain, "First of the 4 DDS domains used (D..D+3 within 200..219)")
      ->check(CLI::Range(200, 216))
      ->capture_default_str();
  app.add_option("--dds-config", o.dds_config, "Cyclone DDS config of every participant")->capture_default_str();
  app.add_option("--worker-binary", o.worker_binary, "cgnp-worker")->capture_default_str();
  app.add_option("--config", o.config, "Training config whose network template is used")->capture_default_str();
  app.add_option("--scenario", o.scenario, "Goal Defending scenario of part 3")->capture_default_str();
  app.add_option("--workers", o.workers, "Worker processes")->check(CLI::Range(1, 16))->capture_default_str();
  app.add_option("--worker-threads", o.worker_threads, "Threads per worker in part 2")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--tasks", o.tasks, "Tasks per measured EvaluateAll in part 2")
      ->check(CLI::Range(100, 1000000))
      ->capture_default_str();
  app.add_option("--repetitions", o.repetitions, "Measured EvaluateAll calls per setting in part 2 (the median counts)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--capacity", o.capacities, "Worker --capacity values tried in part 2 after the default")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--raw-round-trips", o.raw_round_trips, "Round trips per raw DDS measurement")
      ->check(CLI::Range(10, 1000000))
      ->capture_default_str();
  app.add_option("--genomes", o.genomes, "Genomes per round in part 3")->check(CLI::Range(2, 100000))->capture_default_str();
  app.add_option("--shots", o.shots, "Shots per evaluation in part 3")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--efficiency-repetitions", o.efficiency_repetitions, "Repetitions of A B B A per condition in part 3")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--competing-load", o.competing_load,
                 "Spinning processes beside part 3's second condition (0: the quiet one only)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  app.add_option("--seed", o.seed, "Seed of the random genomes")->capture_default_str();
  app.add_flag("--verbose", o.verbose, "Log the dispatcher's info lines");
  app.add_flag("--echo", o.echo, "Internal: the echo process of the raw DDS measurement")->group("");
  app.add_flag("--spin", o.spin, "Internal: a spinning process of part 3's competing load")->group("");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }
  try {
    if (o.echo) return cgnp::RunEcho(o);
    if (o.spin) return cgnp::RunSpin();
    return cgnp::RunBenchmark(o);
  } catch (const cgnp::InputError& e) {
    std::cerr << "cgnp-dispatch-bench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cgnp-dispatch-bench: error: " << e.what() << "\n";
    return 1;
  }
}
