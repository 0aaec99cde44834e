#include "harness.h"

#include <signal.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dds/topics.h"
#include "normalised_outputs.h"
#include "proto/training.pb.h"

namespace cgnp::testing {

std::string SourcePath(const std::string& relative) { return std::string(CGNP_SOURCE_DIR) + "/" + relative; }
std::string LoopbackConfig() { return SourcePath("configs/dds/loopback.xml"); }
std::string CoordinatorBinary() { return CGNP_COORDINATOR_BIN; }
std::string WorkerBinary() { return CGNP_WORKER_BIN; }

int TestDomain() {
  const ::testing::UnitTest& unit = *::testing::UnitTest::GetInstance();
  const ::testing::TestInfo* current = unit.current_test_info();
  int index = 0;
  for (int s = 0; s < unit.total_test_suite_count(); ++s) {
    const ::testing::TestSuite& suite = *unit.GetTestSuite(s);
    for (int t = 0; t < suite.total_test_count(); ++t, ++index) {
      const ::testing::TestInfo& info = *suite.GetTestInfo(t);
      if (current && std::string(info.test_suite_name()) == current->test_suite_name() &&
          std::string(info.name()) == current->name())
        return 100 + index;
    }
  }
  return 99;
}

Process::Process(std::vector<std::string> argv, const std::string& log)
    : child_(argv, ChildOptions{.stdout_path = log, .stderr_path = kSameAsStdout, .append = true,
                                .process_group = 0}) {}

void Process::Signal(int sig) const {
  if (pid() > 0) ::kill(pid(), sig);
}

int Process::Wait(std::chrono::seconds timeout) {
  const std::optional<int> status = child_.WaitUntil(std::chrono::steady_clock::now() + timeout);
  return status ? *status : -1;
}

bool WaitFor(const std::function<bool()>& condition, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return condition();
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool FileContains(const std::string& path, const std::string& needle) {
  return ReadText(path).find(needle) != std::string::npos;
}

int CountInFile(const std::string& path, const std::string& needle) {
  const std::string text = ReadText(path);
  int n = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

RunOutputs ReadOutputs(const std::string& out_dir) {
  RunOutputs o;
  o.best = ReadText(out_dir + "/best.textproto");
  o.generations = GenerationsWithoutSeconds(ReadText(out_dir + "/generations.csv"));
  const std::string summary = ReadText(out_dir + "/summary.json");
  if (!summary.empty()) o.summary = SummaryWithoutTimings(nlohmann::json::parse(summary)).dump();
  return o;
}

std::vector<std::string> TrainCommand(const std::string& config, const std::string& out, int domain,
                                      std::vector<std::string> extra) {
  std::vector<std::string> cmd = {CoordinatorBinary(), "train", "--config", config, "--out", out,
                                  "--domain", std::to_string(domain), "--dds-config", LoopbackConfig()};
  cmd.insert(cmd.end(), extra.begin(), extra.end());
  return cmd;
}

std::vector<std::string> WorkerCommand(int domain, std::vector<std::string> extra) {
  std::vector<std::string> cmd = {WorkerBinary(), "serve", "--threads", "1", "--domain", std::to_string(domain),
                                  "--dds-config", LoopbackConfig()};
  cmd.insert(cmd.end(), extra.begin(), extra.end());
  return cmd;
}

std::string WriteConfig(const TempDir& dir, const std::string& name, int seed,
                        const std::string& dispatch, int generations, int population) {
  const std::string path = dir / (name + ".textproto");
  std::ofstream(path) << "name: \"" << name << "\"\n"
                      << "network: \"" << SourcePath("configs/networks/goal_defending.textproto") << "\"\n"
                      << "scenario: \"" << SourcePath("configs/scenarios/smoke_goal_defending.textproto") << "\"\n"
                      << "seed: " << seed << "\nevaluation_seed: 7\n"
                      << "ga { population: " << population << " generations: " << generations << " }\n"
                      << "hill_climbing { top_fraction: 0.125 max_rounds: 2 }\n"
                      << "dispatch { " << dispatch << " }\n";
  return path;
}

RunOutputs InProcess(const std::string& config, const TempDir& dir, const std::string& name,
                     const std::vector<std::string>& extra) {
  const std::string out = dir / ("in_process_" + name);
  std::vector<std::string> argv = {CoordinatorBinary(), "train", "--config", config, "--out", out, "--in-process",
                                   "--threads", "2"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  Process p(argv, dir / ("in_process_" + name + ".log"));
  EXPECT_EQ(p.Wait(std::chrono::seconds(120)), 0);
  return ReadOutputs(out);
}

int GenerationsDone(const std::string& out) {
  std::ifstream in(out + "/checkpoint.pb", std::ios::binary);
  pb::Checkpoint checkpoint;
  if (!in || !checkpoint.ParseFromIstream(&in)) return -1;
  return checkpoint.generation();
}

nlohmann::json Summary(const std::string& out) { return nlohmann::json::parse(ReadText(out + "/summary.json")); }

dds::RunDefinitionMsg PublishedRun(int domain, std::chrono::seconds timeout) {
  dds::Entity participant = dds::CreateParticipant(domain);
  dds::Entity topic = dds::CreateTopic(participant.get(), dds::TopicKind::kRunDefinition);
  dds::Entity reader = dds::CreateReader(participant.get(), topic.get(), dds::TopicKind::kRunDefinition);
  dds::RunDefinitionMsg run;
  WaitFor([&] {
    for (dds::RunDefinitionMsg& r : dds::TakeRunDefinitions(reader.get()))
      if (r.alive && !r.definition.empty()) run = std::move(r);
    return !run.run_id.empty();
  }, timeout);
  return run;
}

std::vector<nlohmann::json> EveryProgress(const std::string& monitor_log) {
  const std::string text = ReadText(monitor_log);
  // Every list starts with a line "[" (the monitor prints an element a line); the last one
  // may still be being written, and then does not parse.
  std::vector<size_t> starts;
  if (text.rfind("[\n", 0) == 0) starts.push_back(0);
  for (size_t at = text.find("\n[\n"); at != std::string::npos; at = text.find("\n[\n", at + 1)) starts.push_back(at + 1);
  std::vector<nlohmann::json> records;
  for (size_t i = 0; i < starts.size(); ++i) {
    const size_t end = i + 1 < starts.size() ? starts[i + 1] : text.size();
    const nlohmann::json runs = nlohmann::json::parse(text.substr(starts[i], end - starts[i]), nullptr, false);
    if (!runs.is_discarded() && runs.is_array() && !runs.empty() && runs[0].is_object()) records.push_back(runs[0]);
  }
  return records;
}

nlohmann::json LatestProgress(const std::string& monitor_log) {
  const std::vector<nlohmann::json> records = EveryProgress(monitor_log);
  return records.empty() ? nlohmann::json::object() : records.back();
}

void ExpectSameOutputs(const RunOutputs& a, const RunOutputs& b) {
  EXPECT_FALSE(a.best.empty());
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.generations, b.generations);
  EXPECT_EQ(a.summary, b.summary);
}

}  // namespace cgnp::testing
