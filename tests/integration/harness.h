#ifndef CGNP_TESTS_INTEGRATION_HARNESS_H_
#define CGNP_TESTS_INTEGRATION_HARNESS_H_

// Real processes over real DDS on loopback, for the integration tests: start coordinators
// and workers, wait for events in their logs or on DDS, compare outputs. Every process runs
// in its own process group and is killed (after SIGCONT) when its handle goes, so a failing
// test leaves nothing behind.
#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_runner.h"
#include "dds/messages.h"
#include "util/child_process.h"

namespace cgnp::testing {

std::string SourcePath(const std::string& relative);
std::string LoopbackConfig();   // configs/dds/loopback.xml, absolute

// A test's process: argv[0] with the rest as arguments, stdout and stderr appended to `log`,
// in a process group of its own, killed with its group (after SIGCONT) when it goes.
class Process {
 public:
  Process(std::vector<std::string> argv, const std::string& log);

  pid_t pid() const { return child_.pid(); }
  // Sends `sig` to the process itself (not its group).
  void Signal(int sig) const;
  // Waits for the exit; returns the exit status (128 + signal when killed), or -1 on timeout.
  int Wait(std::chrono::seconds timeout);
  bool running() { return child_.Running(); }

 private:
  ChildProcess child_;
};

// Polls `condition` every 20 ms until it holds or `timeout` passes; returns whether it held.
bool WaitFor(const std::function<bool()>& condition, std::chrono::seconds timeout);

std::string ReadText(const std::string& path);
bool FileContains(const std::string& path, const std::string& needle);
// Occurrences of `needle` in the file.
int CountInFile(const std::string& path, const std::string& needle);

// The outputs of a run that must agree between any two runs of one config and seed:
// best.textproto as it is, generations.csv without its seconds column, summary.json
// without wall_seconds, workers_seen and dispatch.
struct RunOutputs {
  std::string best;
  std::string generations;
  std::string summary;
};
RunOutputs ReadOutputs(const std::string& out_dir);

// Writes DIR/NAME.textproto: the smoke run (goal defending on the 30-shot smoke scenario)
// with the given GA size and dispatch settings (the default: a 1 s reassignment bound, so
// stuck tasks move quickly). Returns its path.
std::string WriteConfig(const TempDir& dir, const std::string& name, int seed = 1,
                        const std::string& dispatch = "reassign_bound_s: 1 no_worker_timeout_s: 60",
                        int generations = 4, int population = 16);

// The in-process run of a config (into DIR/in_process_NAME), with `extra` arguments of
// train: the reference every distributed run must equal.
RunOutputs InProcess(const std::string& config, const TempDir& dir, const std::string& name,
                     const std::vector<std::string>& extra = {});

// Expects two runs' outputs to be equal (and not empty).
void ExpectSameOutputs(const RunOutputs& a, const RunOutputs& b);

// GA generations a run in OUT has finished, from its checkpoint (written after every
// generation, temp file then rename): -1 before the first. What tests wait on to know a
// run is under way, rather than on the console's wording.
int GenerationsDone(const std::string& out);

// OUT/summary.json, parsed.
nlohmann::json Summary(const std::string& out);

// The run definition a coordinator publishes on `domain` (a durable topic, so it may have
// been published before), read by a participant of this process with the DDS config in
// effect (CYCLONEDDS_URI), which is gone on return. Waits up to `timeout`; the run id is
// empty if none came.
dds::RunDefinitionMsg PublishedRun(int domain, std::chrono::seconds timeout);

// The progress records of a run (their fields as `monitor --json` names them) that the
// following `cgnp-coordinator monitor --json` writing into `monitor_log` printed, in order:
// it prints every run it sees as a JSON list each time one changes; each list gives the
// record of its first run. A list still being written is left out.
std::vector<nlohmann::json> EveryProgress(const std::string& monitor_log);
// The last of them: an empty object before the first list.
nlohmann::json LatestProgress(const std::string& monitor_log);

// A DDS domain of the running test's own: 100 + the test's index among every test of this
// binary, so that tests running at once (ctest -j) never share one.
int TestDomain();

std::string CoordinatorBinary();
std::string WorkerBinary();

// Common command lines. `extra` is appended.
std::vector<std::string> TrainCommand(const std::string& config, const std::string& out, int domain,
                                      std::vector<std::string> extra = {});
std::vector<std::string> WorkerCommand(int domain, std::vector<std::string> extra = {});

}  // namespace cgnp::testing

#endif  // CGNP_TESTS_INTEGRATION_HARNESS_H_
