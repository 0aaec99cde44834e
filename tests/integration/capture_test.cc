// Watching a run with standard tools: tshark captures a smoke run on loopback, on the RTPS
// ports of the run's domain only, and its RTPS dissector finds every topic of the project
// in the capture (README, "Watching a run").
#include <gtest/gtest.h>

#include <unistd.h>

#include <set>
#include <sstream>

#include "harness.h"

namespace cgnp::testing {
namespace {

using std::chrono::seconds;

// The RTPS port range of a DDS domain (the standard mapping: 7400 + 250 x domain, 250
// ports per domain).
std::string DomainPorts(int domain) {
  const int first = 7400 + 250 * domain;
  return std::to_string(first) + "-" + std::to_string(first + 249);
}

TEST(CaptureTest, TsharkSeesTheProjectsTopicsOnLoopback) {
  if (::access("/usr/bin/tshark", X_OK) != 0) GTEST_SKIP() << "tshark is not installed (scripts/packages.txt has it)";
  TempDir dir;
  const int domain = TestDomain();
  const std::string pcap = dir / "run.pcapng", tshark_log = dir / "tshark.log";
  Process capture({"/usr/bin/tshark", "-i", "lo", "-f", "udp portrange " + DomainPorts(domain), "-w", pcap}, tshark_log);
  ASSERT_TRUE(WaitFor([&] { return FileContains(tshark_log, "Capture started") || FileContains(tshark_log, "Capturing on"); },
                      seconds(30)))
      << ReadText(tshark_log);
  Process run(TrainCommand(SourcePath("configs/smoke.textproto"), dir / "out", domain, {"--local-workers", "1"}),
              dir / "coordinator.log");
  ASSERT_EQ(run.Wait(seconds(120)), 0) << ReadText(dir / "coordinator.log");
  capture.Signal(SIGINT);   // tshark writes out what it has and exits
  ASSERT_EQ(capture.Wait(seconds(30)), 0) << ReadText(tshark_log);

  Process read({"/usr/bin/tshark", "-r", pcap, "-Y", "rtps", "-T", "fields", "-e", "rtps.param.topicName"},
               dir / "topics.txt");
  ASSERT_EQ(read.Wait(seconds(60)), 0) << ReadText(dir / "topics.txt");
  std::set<std::string> topics;
  std::istringstream lines(ReadText(dir / "topics.txt"));
  for (std::string line; std::getline(lines, line, '\n');) {
    std::istringstream names(line);
    for (std::string name; std::getline(names, name, ',');) topics.insert(name);
  }
  for (const char* topic : {"cgnp_run_definition", "cgnp_tasks", "cgnp_results", "cgnp_worker_status", "cgnp_progress"})
    EXPECT_TRUE(topics.count(topic)) << topic << " not in the capture";
}

}  // namespace
}  // namespace cgnp::testing
