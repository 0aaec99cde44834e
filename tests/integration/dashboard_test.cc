// `cgnp-coordinator dashboard` as a real process on 127.0.0.1 (a port the system picks),
// fetched over HTTP: a run trained in-process shows in the runs JSON with the values of its
// summary.json and its generations.csv as its curve; a run trained over DDS shows live, its
// curve gaining points, then as done; and, where Debian's chromium is installed, the page
// renders the runs table in a headless browser that can reach loopback only.
#include <unistd.h>

#include <gtest/gtest.h>
#include <httplib.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <optional>

#include <nlohmann/json.hpp>

#include "harness.h"

namespace cgnp::testing {
namespace {

using nlohmann::json;
using std::chrono::seconds;

class DashboardTest : public ::testing::Test {
 protected:
  // Starts the dashboard on --runs dir_/runs and waits for the URL it prints.
  void StartDashboard() {
    std::filesystem::create_directories(dir_ / "runs");
    dashboard_.emplace(std::vector<std::string>{CoordinatorBinary(), "dashboard", "--runs", dir_ / "runs", "--listen",
                                                "127.0.0.1:0", "--domain", std::to_string(TestDomain()),
                                                "--dds-config", LoopbackConfig()},
                       dir_ / "dashboard.log");
    // The port the line "dashboard: http://127.0.0.1:PORT/" names (no <regex>: GCC 12's
    // warns under the sanitizer build).
    const std::string prefix = "dashboard: http://127.0.0.1:";
    ASSERT_TRUE(WaitFor(
        [&] {
          const std::string log = ReadText(dir_ / "dashboard.log");
          const size_t at = log.find(prefix);
          if (at == std::string::npos) return false;
          const size_t digits = at + prefix.size(), slash = log.find('/', digits);
          if (slash == std::string::npos || slash == digits) return false;
          port_ = std::stoi(log.substr(digits, slash - digits));
          return true;
        },
        seconds(10)))
        << ReadText(dir_ / "dashboard.log");
  }

  httplib::Result Get(const std::string& path) const {
    httplib::Client client("127.0.0.1", port_);
    return client.Get(path);
  }

  json GetJson(const std::string& path) const {
    const auto r = Get(path);
    if (!r || r->status != 200) return nullptr;
    return json::parse(r->body);
  }

  // The row of `id` in /api/runs, null when it is not there (yet).
  json Row(const std::string& id) const {
    const json runs = GetJson("/api/runs");
    if (runs.is_null()) return nullptr;
    for (const json& row : runs["runs"])
      if (row["id"] == id) return row;
    return nullptr;
  }

  // The id of the first live run named `stage`, "" while there is none.
  std::string LiveId(const std::string& stage) const {
    const json runs = GetJson("/api/runs");
    if (runs.is_null()) return "";
    for (const json& row : runs["runs"])
      if (row["source"] == "dds" && row["stage"] == stage) return row["id"];
    return "";
  }

  TempDir dir_;
  std::optional<Process> dashboard_;
  int port_ = 0;
};

// `text` as a URL query value: every byte but letters and digits percent-encoded.
std::string QueryValue(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    char hex[4];
    std::snprintf(hex, sizeof hex, "%%%02X", c);
    out += std::isalnum(c) ? std::string(1, static_cast<char>(c)) : std::string(hex);
  }
  return out;
}

// generations.csv's max, mean and min columns, row by row.
std::vector<std::vector<double>> CsvColumns(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);   // the header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    double g, max, mean, min;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &g, &max, &mean, &min) == 4) rows.push_back({g, max, mean, min});
  }
  return rows;
}

TEST_F(DashboardTest, AFinishedRunShowsAsItsSummaryAndItsCurveAsItsGenerations) {
  const std::string config = WriteConfig(dir_, "smoke");
  const std::string out = dir_ / "runs/smoke";
  Process train({CoordinatorBinary(), "train", "--config", config, "--out", out, "--in-process", "--threads", "2"},
                dir_ / "train.log");
  StartDashboard();
  ASSERT_EQ(train.Wait(seconds(60)), 0) << ReadText(dir_ / "train.log");
  const json summary = Summary(out);

  json row;
  ASSERT_TRUE(WaitFor([&] { return !(row = Row("folder/smoke")).is_null() && row["status"] == "done"; }, seconds(10)));
  EXPECT_EQ(row["name"], "smoke");
  EXPECT_EQ(row["stage"], summary["name"]);
  EXPECT_EQ(row["best"], summary["best_fitness"]);
  EXPECT_EQ(row["evaluations"], summary["evaluations"]);
  EXPECT_EQ(row["workers"], summary["workers_seen"]);
  EXPECT_EQ(row["elapsed_s"], summary["wall_seconds"]);
  EXPECT_EQ(row["generations"], 4);

  const json run = GetJson("/api/run?id=folder%2Fsmoke");
  ASSERT_FALSE(run.is_null());
  const auto csv = CsvColumns(out + "/generations.csv");
  ASSERT_EQ(run["curve"].size(), csv.size());
  ASSERT_GE(csv.size(), 5u);
  for (std::size_t i = 0; i < csv.size(); ++i) {
    EXPECT_EQ(run["curve"][i]["generation"], csv[i][0]);
    EXPECT_EQ(run["curve"][i]["max"], csv[i][1]);
    EXPECT_EQ(run["curve"][i]["mean"], csv[i][2]);
    EXPECT_EQ(run["curve"][i]["min"], csv[i][3]);
  }

  const auto page = Get("/run?id=folder%2Fsmoke");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("data-page=\"run\""), std::string::npos);
  EXPECT_NE(page->body.find("<svg id=\"curve\""), std::string::npos);
  const auto script = Get("/app.js");
  ASSERT_TRUE(script);
  EXPECT_NE(script->body.find("drawCurve"), std::string::npos);
}

TEST_F(DashboardTest, ARunOverDdsShowsLiveItsCurveGainingPointsThenAsDone) {
  StartDashboard();
  const std::string config = WriteConfig(dir_, "live", 1, "reassign_bound_s: 1", 8);
  Process worker(WorkerCommand(TestDomain()), dir_ / "worker.log");
  Process coordinator(TrainCommand(config, dir_ / "runs/live", TestDomain()), dir_ / "coordinator.log");
  std::string id;
  ASSERT_TRUE(WaitFor([&] { return !(id = LiveId("live")).empty(); }, seconds(30))) << ReadText(dir_ / "dashboard.log");
  // The curve as the dashboard answers it now.
  const auto curve = [&] {
    const json run = GetJson("/api/run?id=" + QueryValue(id));
    return run.is_null() ? json::array() : run["curve"];
  };
  const std::size_t first = curve().size();
  bool gained = false;
  WaitFor([&] { return (gained = curve().size() > first) || !coordinator.running(); }, seconds(60));
  EXPECT_TRUE(gained) << "the curve gained no point while the run went";
  ASSERT_EQ(coordinator.Wait(seconds(60)), 0) << ReadText(dir_ / "coordinator.log");

  json live;
  ASSERT_TRUE(WaitFor([&] { return !(live = Row(id)).is_null() && live["status"] == "done"; }, seconds(10)))
      << live.dump();
  const json summary = Summary(dir_ / "runs/live");
  EXPECT_EQ(live["best"], summary["best_fitness"]);
  EXPECT_EQ(live["generations"], 8);
  const json points = curve();
  ASSERT_GE(points.size(), 3u);
  for (std::size_t i = 1; i < points.size(); ++i) EXPECT_GT(points[i]["generation"], points[i - 1]["generation"]);
  EXPECT_EQ(points.back()["max"], summary["best_fitness"]);
  const json folder = Row("folder/live");
  ASSERT_FALSE(folder.is_null());
  EXPECT_EQ(folder["best"], summary["best_fitness"]);
  EXPECT_EQ(folder["status"], "done");
}

constexpr char kChromium[] = "/usr/bin/chromium";

// The page at `url` after its script ran, as headless Chromium dumps it. Chromium reaches
// nothing but loopback: every other host name resolves to nothing, any other address goes
// to a proxy on a closed local port, and its background services are off.
std::string RenderedPage(const TempDir& dir, const std::string& url) {
  Process chromium({kChromium, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
                    "--disable-background-networking", "--disable-component-update", "--disable-sync",
                    "--disable-default-apps", "--disable-extensions", "--disable-domain-reliability", "--no-pings",
                    "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1", "--proxy-server=127.0.0.1:9",
                    "--user-data-dir=" + (dir / "chromium"), "--virtual-time-budget=3000", "--dump-dom", url},
                   dir / "chromium.log");
  EXPECT_EQ(chromium.Wait(seconds(30)), 0) << ReadText(dir / "chromium.log");
  return ReadText(dir / "chromium.log");
}

TEST_F(DashboardTest, TheRunsPageRendersTheTableInAHeadlessBrowser) {
  if (access(kChromium, X_OK) != 0) GTEST_SKIP() << kChromium << " is not installed (Debian's chromium)";
  // A finished run's files: the smoke run's, pinned in tests/data/golden (whose
  // generations.csv is kept without its seconds column, put back here).
  std::filesystem::create_directories(dir_ / "runs/smoke");
  std::filesystem::copy_file(SourcePath("tests/data/golden/smoke/summary.json"), dir_ / "runs/smoke/summary.json");
  std::ifstream golden(SourcePath("tests/data/golden/smoke/generations.csv"));
  std::ofstream csv(dir_ / "runs/smoke/generations.csv");
  std::string line;
  for (bool header = true; std::getline(golden, line); header = false) csv << line << (header ? ",seconds" : ",0") << "\n";
  csv.close();
  StartDashboard();
  const std::string page = RenderedPage(dir_, "http://127.0.0.1:" + std::to_string(port_) + "/");
  EXPECT_NE(page.find("<tr data-id=\"folder/smoke\"><td><a href=\"/run?id=folder%2Fsmoke\">smoke</a></td>"),
            std::string::npos)
      << page;
  EXPECT_NE(page.find("<td class=\"num\">4 + 2 hc</td><td class=\"num\">2.59389</td><td class=\"num\">396</td>"),
            std::string::npos);   // generation, best_fitness to 6 digits, evaluations
  EXPECT_NE(page.find("<td class=\"status done\">done</td>"), std::string::npos);
}

}  // namespace
}  // namespace cgnp::testing
