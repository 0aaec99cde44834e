// `cgnp-coordinator dashboard` as a real process on 127.0.0.1 (a port the system picks),
// fetched over HTTP: a run trained in-process shows in the runs JSON with the values of its
// summary.json and its generations.csv as its curve; a run trained over DDS shows live, its
// curve gaining points, then as done; and, where Debian's chromium is installed, the pages
// render in a headless browser that can reach loopback only: the runs table, the seeds of a
// stage overlaid, and a live run seen by a dashboard started after its 5th generation, whose
// history a rogue participant forges: the whole curve from generation 0, equal to the run's
// own rows, gaining points; its current best network drawn and a shot replayed while it
// trains (from the folder its run.json names); both workers, then one once the other is
// killed; the run lost once its coordinator is killed.
#include <unistd.h>

#include <gtest/gtest.h>
#include <httplib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <thread>
#include <tuple>
#include <utility>

#include <nlohmann/json.hpp>

#include "cgnp/network_io.h"
#include "dds/dds_config.h"
#include "dds/messages.h"
#include "dds/topics.h"
#include "harness.h"

namespace cgnp::testing {
namespace {

using nlohmann::json;
using std::chrono::seconds;

class DashboardTest : public ::testing::Test {
 protected:
  // Starts the dashboard on --runs dir_/runs, with `flags` besides, and waits for the URL it prints.
  void StartDashboard(const std::vector<std::string>& flags = {}) {
    std::filesystem::create_directories(dir_ / "runs");
    std::vector<std::string> argv = {CoordinatorBinary(), "dashboard", "--runs", dir_ / "runs", "--listen",
                                     "127.0.0.1:0", "--domain", std::to_string(TestDomain()),
                                     "--dds-config", LoopbackConfig()};
    argv.insert(argv.end(), flags.begin(), flags.end());
    dashboard_.emplace(argv, dir_ / "dashboard.log");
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
  // run.json says what summary.json does of the config; in-process, the run has no DDS id.
  const json identity = json::parse(ReadText(out + "/run.json"));
  EXPECT_EQ(identity["run_id"], "");
  EXPECT_EQ(identity["config_path"], summary["config_path"]);
  EXPECT_EQ(identity["config_content_hash"], summary["config_content_hash"]);
  EXPECT_EQ(identity["preset"], summary["preset"]);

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
  EXPECT_EQ("dds/" + json::parse(ReadText(dir_ / "runs/live/run.json"))["run_id"].get<std::string>(), id)
      << "run.json names the id the run published under";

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
// `what` is "--dump-dom" or "--screenshot=FILE" (with a --window-size).
int RunChromium(const TempDir& dir, const std::string& url, const std::string& log, std::vector<std::string> what) {
  std::vector<std::string> argv = {kChromium, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
                                   "--disable-background-networking", "--disable-component-update", "--disable-sync",
                                   "--disable-default-apps", "--disable-extensions", "--disable-domain-reliability",
                                   "--no-pings", "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",
                                   "--proxy-server=127.0.0.1:9", "--user-data-dir=" + (dir / "chromium"),
                                   "--virtual-time-budget=3000"};
  argv.insert(argv.end(), what.begin(), what.end());
  argv.push_back(url);
  Process chromium(argv, log);
  return chromium.Wait(seconds(30));
}

std::string RenderedPage(const TempDir& dir, const std::string& url, const std::string& name = "chromium") {
  const std::string log = dir / (name + ".log");
  EXPECT_EQ(RunChromium(dir, url, log, {"--dump-dom"}), 0) << ReadText(log);
  return ReadText(log);
}

// Where screenshots go: $CGNP_TEST_ARTIFACTS/dashboard, else test-artifacts/dashboard in the
// build folder (beside bin/).
std::filesystem::path ArtifactsDir() {
  const char* env = std::getenv("CGNP_TEST_ARTIFACTS");
  const std::filesystem::path root =
      env && *env ? std::filesystem::path(env) : std::filesystem::path(CoordinatorBinary()).parent_path().parent_path() / "test-artifacts";
  std::filesystem::create_directories(root / "dashboard");
  return root / "dashboard";
}

// A screenshot of `url` at `width` x `height` into the artifacts folder; returns its path.
std::string Screenshot(const TempDir& dir, const std::string& url, const std::string& name, int width, int height) {
  const std::string png = ArtifactsDir() / (name + ".png");
  std::filesystem::remove(png);
  const std::string log = dir / (name + ".log");
  EXPECT_EQ(RunChromium(dir, url, log,
                        {"--screenshot=" + png, "--window-size=" + std::to_string(width) + "," + std::to_string(height),
                         "--hide-scrollbars"}),
            0)
      << ReadText(log);
  return png;
}

// A finished run's files from tests/data/golden/STAGE in DIR: its summary.json (config_path
// pointed at the stage's config here), its generations.csv with the seconds column it is
// kept without put back, and its networks.
void WriteGoldenRun(const std::string& stage, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  json summary = json::parse(ReadText(SourcePath("tests/data/golden/" + stage + "/summary.json")));
  const std::string config = SourcePath("configs/stages/" + stage + ".textproto");
  if (std::filesystem::exists(config)) {   // the golden summaries are kept without it
    summary["config_path"] = config;
    summary.erase("config_content_hash");
  }
  std::ofstream(dir / "summary.json") << summary.dump(2) << "\n";
  std::ifstream golden(SourcePath("tests/data/golden/" + stage + "/generations.csv"));
  std::ofstream csv(dir / "generations.csv");
  std::string line;
  for (bool header = true; std::getline(golden, line); header = false) csv << line << (header ? ",seconds" : ",0") << "\n";
  for (const char* network : {"best.textproto", "ga_best.textproto", "gen0_best.textproto"})
    if (std::filesystem::exists(SourcePath("tests/data/golden/" + stage + "/" + network)))
      std::filesystem::copy_file(SourcePath("tests/data/golden/" + stage + "/" + network), dir / network);
}

// The opening tag of the element whose id is `id` in a rendered page, "" when there is none.
std::string Tag(const std::string& page, const std::string& id) {
  const std::size_t at = page.find("id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  const std::size_t open = page.rfind('<', at), close = page.find('>', at);
  return close == std::string::npos ? "" : page.substr(open, close - open + 1);
}

// The value of attribute `name` in `tag`, "" when it has none.
std::string Attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = tag.find(key);
  if (at == std::string::npos) return "";
  const std::size_t from = at + key.size();
  return tag.substr(from, tag.find('"', from) - from);
}

// The text of the element whose id is `id` (no markup inside), "" when there is none.
std::string TextOf(const std::string& page, const std::string& id) {
  const std::string tag = Tag(page, id);
  if (tag.empty()) return "";
  const std::size_t from = page.find(tag) + tag.size();
  return page.substr(from, page.find('<', from) - from);
}

TEST_F(DashboardTest, TheRunsPageRendersTheTableInAHeadlessBrowser) {
  if (access(kChromium, X_OK) != 0) GTEST_SKIP() << kChromium << " is not installed (Debian's chromium)";
  // A finished run's files: the smoke run's, pinned in tests/data/golden.
  WriteGoldenRun("smoke", dir_ / "runs/smoke");
  StartDashboard();
  const std::string page = RenderedPage(dir_, "http://127.0.0.1:" + std::to_string(port_) + "/");
  EXPECT_NE(page.find("<tr data-id=\"folder/smoke\"><td><a href=\"/run?id=folder%2Fsmoke\">smoke</a></td>"),
            std::string::npos)
      << page;
  // Generation, best_fitness to 6 significant digits (JavaScript's toPrecision(6)), evaluations.
  const json summary = json::parse(ReadText(SourcePath("tests/data/golden/smoke/summary.json")));
  const double best = summary["best_fitness"].get<double>();
  char cells[160];
  std::snprintf(cells, sizeof cells, "<td class=\"num\">4 + 2 hc</td><td class=\"num\">%.*f</td><td class=\"num\">%d</td>",
                std::max(0, 5 - static_cast<int>(std::floor(std::log10(best)))), best, summary["evaluations"].get<int>());
  EXPECT_NE(page.find(cells), std::string::npos) << cells;
  EXPECT_NE(page.find("<td class=\"status done\">done</td>"), std::string::npos);
}

// The seed folders of one stage (the smoke run's golden files, twice, the second's curve
// a little higher) overlaid on the run page of either.
TEST_F(DashboardTest, TheSeedsOfAStageAreOverlaidOnTheRunPage) {
  if (access(kChromium, X_OK) != 0) GTEST_SKIP() << kChromium << " is not installed (Debian's chromium)";
  for (const char* seed : {"seed_1", "seed_2"}) {
    const std::filesystem::path dir = std::filesystem::path(dir_ / "runs/stage") / seed;
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(SourcePath("tests/data/golden/smoke/summary.json"), dir / "summary.json");
    std::ifstream golden(SourcePath("tests/data/golden/smoke/generations.csv"));
    std::ofstream csv(dir / "generations.csv");
    std::string line;
    std::getline(golden, line);
    csv << line << ",seconds\n";
    while (std::getline(golden, line)) {
      double g, max, mean, min, evaluations;
      ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf", &g, &max, &mean, &min, &evaluations), 5) << line;
      if (std::string(seed) == "seed_2") max += 0.5;
      csv << g << "," << max << "," << mean << "," << min << "," << evaluations << ",0\n";
    }
  }
  StartDashboard();
  const std::string page =
      RenderedPage(dir_, "http://127.0.0.1:" + std::to_string(port_) + "/run?id=folder%2Fstage%2Fseed_1");
  const std::string chart = Tag(page, "seeds");
  ASSERT_FALSE(chart.empty()) << page;
  EXPECT_EQ(chart.find(" hidden"), std::string::npos) << chart;
  const std::size_t svg = page.find("<svg", page.find(chart));
  const std::string seeds = page.substr(svg, page.find('>', svg) - svg + 1);
  EXPECT_EQ(Attribute(seeds, "data-seeds"), "2") << seeds;
  EXPECT_EQ(Attribute(seeds, "data-first"), "0");
  EXPECT_EQ(Attribute(seeds, "data-count"), "7");   // generations 0..4 and 2 hill-climbing rounds
  EXPECT_NE(page.find("class=\"band\""), std::string::npos) << "the band of one sd";
  EXPECT_NE(page.find("data-id=\"folder/stage/seed_2\""), std::string::npos);
}

// How many times `needle` occurs in `text`.
int Occurrences(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

// The element whose id is `id`, from its opening tag to the first `close` after it.
std::string Element(const std::string& page, const std::string& id, const std::string& close) {
  const std::string tag = Tag(page, id);
  if (tag.empty()) return "";
  const std::size_t from = page.find(tag);
  return page.substr(from, page.find(close, from) - from);
}

// What `cgnp-worker eval` says shot `shot` of `scenario` ended as: the count that playing
// shots 0..shot added to playing shots 0..shot-1.
std::string EvalOutcome(const TempDir& dir, const std::string& network, const std::string& scenario, int shot,
                        std::uint64_t seed) {
  const auto metrics = [&](int shots) {
    if (shots == 0) return json{{"saves", 0}, {"goals", 0}, {"timeouts", 0}};
    const std::string log = dir / ("eval_" + std::to_string(shots) + ".json");
    Process eval({WorkerBinary(), "eval", "--network", network, "--scenario", scenario, "--shots", std::to_string(shots),
                  "--seed", std::to_string(seed)},
                 log);
    EXPECT_EQ(eval.Wait(seconds(60)), 0) << ReadText(log);
    return json::parse(ReadText(log))["metrics"];
  };
  const json before = metrics(shot), after = metrics(shot + 1);
  for (const auto& [metric, outcome] : {std::pair{"saves", "save"}, {"goals", "goal"}, {"timeouts", "timeout"}})
    if (after[metric].get<double>() > before[metric].get<double>()) return outcome;
  return "";
}

// A finished keeper run (the stage's pinned outputs): its best network drawn, level by
// level, as many nodes as `cgnp-worker describe` counts; a replay of one of its shots played
// to its end in the browser, ending as `cgnp-worker eval` scores that shot; screenshots of the
// page at desktop and phone sizes.
TEST_F(DashboardTest, TheBestNetworkIsDrawnAndAReplayEndsAsTheEvaluationScoresTheShot) {
  if (access(kChromium, X_OK) != 0) GTEST_SKIP() << kChromium << " is not installed (Debian's chromium)";
  const std::string dir = dir_ / "runs/keeper";
  WriteGoldenRun("keeper", dir);
  StartDashboard();
  const std::string best = dir + "/best.textproto";
  const json graph = GetJson("/api/network?id=folder%2Fkeeper");
  ASSERT_FALSE(graph.is_null());
  const std::string describe_log = dir_ / "describe.json";
  Process describe({WorkerBinary(), "describe", "--network", best}, describe_log);
  ASSERT_EQ(describe.Wait(seconds(30)), 0) << ReadText(describe_log);
  const json described = json::parse(ReadText(describe_log));
  int top = 0;
  for (const json& node : described["nodes"]) top += node["layer"] == 1;
  EXPECT_EQ(graph["graph"]["node_count"], described["node_count"]);
  ASSERT_EQ(graph["graph"]["nodes"].size(), static_cast<std::size_t>(top));

  // Shot 2 of the training's scenario and seed, played at 16 times its speed.
  const int shot = 2;
  const json replay = GetJson("/api/replay?id=folder%2Fkeeper&shot=2");
  ASSERT_FALSE(replay.is_null());
  const std::string scenario = dir_.File("replayed.textproto", replay["scenario_text"].get<std::string>());
  const std::string expected = EvalOutcome(dir_, best, scenario, shot, replay["seed"].get<std::uint64_t>());
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(replay["outcome"], expected);

  const std::string url = "http://127.0.0.1:" + std::to_string(port_) + "/run?id=folder%2Fkeeper&shot=2&play=1&speed=16";
  const std::string page = RenderedPage(dir_, url, "render_replay");
  const std::string network = Element(page, "network", "</svg>");
  ASSERT_FALSE(network.empty()) << page;
  EXPECT_EQ(Attribute(Tag(page, "network"), "data-nodes"), std::to_string(top));
  EXPECT_EQ(Occurrences(network, "<g class=\"node "), top) << network;
  EXPECT_GT(Occurrences(network, "<g class=\"node judgement"), 0);
  EXPECT_GT(Occurrences(network, "<g class=\"node processing"), 0);
  EXPECT_NE(network.find(">true</text>"), std::string::npos) << "an IfStatement's branches labelled";
  const std::string field = Tag(page, "field");
  EXPECT_EQ(Attribute(field, "data-frames"), std::to_string(replay["frames"].size())) << field;
  EXPECT_EQ(Attribute(field, "data-frame"), std::to_string(replay["frames"].size() - 1)) << "played to its end";
  EXPECT_EQ(Attribute(field, "data-outcome"), expected);
  EXPECT_EQ(Occurrences(network, "acted"), 1) << "the node that acted last, marked";
  EXPECT_NE(Tag(page, "try").find(" hidden"), std::string::npos) << "no \"Try a change\" without --allow-eval";

  // A nested network's level, as a click on its node opens it (?graph= opens it at once).
  std::size_t nested = 0;
  while (nested < graph["graph"]["nodes"].size() && !graph["graph"]["nodes"][nested].contains("network")) ++nested;
  ASSERT_LT(nested, graph["graph"]["nodes"].size());
  const json& inner = graph["graph"]["nodes"][nested]["network"];
  const std::string level = "nodes%5B" + std::to_string(nested) + "%5D.network.";
  const std::string opened = RenderedPage(
      dir_, "http://127.0.0.1:" + std::to_string(port_) + "/run?id=folder%2Fkeeper&graph=" + level, "render_nested");
  EXPECT_EQ(Attribute(Tag(opened, "network"), "data-nodes"), std::to_string(inner["nodes"].size()));
  EXPECT_EQ(Occurrences(Element(opened, "network", "</svg>"), "<g class=\"node "), int(inner["nodes"].size()));

  for (const auto& [name, width, height] : {std::tuple{"run_page_desktop", 1280, 2400}, {"run_page_phone", 390, 2300}}) {
    const std::string png = Screenshot(dir_, url, name, width, height);
    EXPECT_GT(std::filesystem::exists(png) ? std::filesystem::file_size(png) : 0, 10000u) << png;
  }
}

// What `cgnp-worker eval` says of `network` on `shots` shots of `scenario` with `seed`.
json EvalJson(const TempDir& dir, const std::string& network, const std::string& scenario, int shots,
              std::uint64_t seed, const std::string& name) {
  const std::string log = dir / (name + ".json");
  Process eval({WorkerBinary(), "eval", "--network", network, "--scenario", scenario, "--shots", std::to_string(shots),
                "--seed", std::to_string(seed)},
               log);
  EXPECT_EQ(eval.Wait(seconds(60)), 0) << ReadText(log);
  return json::parse(ReadText(log));
}

// The exact number a cell of the page's "Try a change" table holds (its data-value), NaN
// when the page has no such cell.
double TryCell(const std::string& page, const std::string& id) {
  const std::string value = Attribute(Tag(page, id), "data-value");
  return value.empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(value);
}

// "Try a change" through the page: a keeper run's best network with node 1's compare value
// set in the form (40 -> 120), on 7 shots of the training's scenario with seed 5, evaluated
// by the dashboard; the page shows the network as it is and its edit side by side, each
// number exactly what `cgnp-worker eval` gives for the network file (the edit made here, with
// protobuf, not by the dashboard) with the same shots and seed. A phone-sized screenshot of
// the form and its result goes to the artifacts.
TEST_F(DashboardTest, AChangeTriedOnThePageScoresAsCgnpWorkerEvalOfTheEditedNetworkFile) {
  if (access(kChromium, X_OK) != 0) GTEST_SKIP() << kChromium << " is not installed (Debian's chromium)";
  const std::string dir = dir_ / "runs/keeper";
  WriteGoldenRun("keeper", dir);
  StartDashboard({"--allow-eval"});
  const json replay = GetJson("/api/replay?id=folder%2Fkeeper");
  ASSERT_FALSE(replay.is_null());
  const std::string scenario = dir_.File("trained.textproto", replay["scenario_text"].get<std::string>());
  const std::string best = dir + "/best.textproto";
  pb::Network edited = ParseNetworkText(ReadText(best), best);
  ASSERT_EQ(edited.nodes(1).if_statement().compare(), 40);
  edited.mutable_nodes(1)->mutable_if_statement()->set_compare(120);
  const std::string edited_file = dir_.File("edited.textproto", NetworkToText(edited));
  const int shots = 7;
  const std::uint64_t seed = 5;
  const json original_eval = EvalJson(dir_, best, scenario, shots, seed, "eval_original");
  const json edited_eval = EvalJson(dir_, edited_file, scenario, shots, seed, "eval_edited");
  ASSERT_NE(edited_eval["fitness"], original_eval["fitness"]) << "an edit that changes nothing tests nothing";

  const std::string url = "http://127.0.0.1:" + std::to_string(port_) +
                          "/run?id=folder%2Fkeeper&edit=nodes%5B1%5D&set.compare=120&try_shots=7&try_seed=5&evaluate=1";
  const std::string page = RenderedPage(dir_, url, "render_try");
  const std::string table = Tag(page, "try-result");
  ASSERT_FALSE(table.empty()) << page;
  EXPECT_EQ(table.find(" hidden"), std::string::npos) << table << "\n" << TextOf(page, "try-message");
  EXPECT_EQ(Attribute(table, "data-shots"), "7");
  EXPECT_EQ(Attribute(table, "data-seed"), "5");
  EXPECT_EQ(Attribute(Tag(page, "try-changes"), "data-changes"), "1") << TextOf(page, "try-changes");
  EXPECT_EQ(TryCell(page, "try-original-fitness"), original_eval["fitness"].get<double>());
  EXPECT_EQ(TryCell(page, "try-edited-fitness"), edited_eval["fitness"].get<double>());
  ASSERT_GT(edited_eval["metrics"].size(), 5u);
  for (const auto& [metric, value] : edited_eval["metrics"].items()) {
    EXPECT_EQ(TryCell(page, "try-edited-" + metric), value.get<double>()) << metric;
    EXPECT_EQ(TryCell(page, "try-original-" + metric), original_eval["metrics"][metric].get<double>()) << metric;
  }
  const std::string png = Screenshot(dir_, url, "run_page_try_phone", 390, 2600);
  EXPECT_GT(std::filesystem::exists(png) ? std::filesystem::file_size(png) : 0, 10000u) << png;
}

// A rogue participant on the run's domain, writing cgnp_generation under a real run's id.
struct HistoryForger {
  explicit HistoryForger(int domain) : participant(dds::CreateParticipant(domain)) {
    topic = dds::CreateTopic(participant.get(), dds::TopicKind::kGeneration);
    writer = dds::CreateWriter(participant.get(), topic.get(), dds::TopicKind::kGeneration);
  }

  // Huge and non-finite values at the run's own generations, generations out of order, and
  // a flood of further ones.
  void Forge(const std::string& run_id) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int g = 0; g < 3000; ++g) {
      const double best = g % 3 == 0 ? nan : 1e9;
      dds::Write(writer.get(), dds::GenerationMsg{.run_id = run_id, .generation = 2999 - g, .phase = "ga",
                                                  .best = best, .mean = -1e9, .min = -1e9, .evaluations = 1});
    }
  }

  dds::Entity participant, topic, writer;
};

// Counts the rows of the workers table that are alive in a rendered page.
int AliveWorkers(const std::string& page) {
  const std::string section = Tag(page, "workers");
  return section.empty() || Attribute(section, "data-alive").empty() ? -1 : std::stoi(Attribute(section, "data-alive"));
}

TEST_F(DashboardTest, ALateDashboardDrawsTheWholeForgedRunAndSeesWorkersAndTheCoordinatorGo) {
  // Without Debian's chromium, the same through the JSON the page draws.
  const bool browser = access(kChromium, X_OK) == 0;
  dds::SelectDdsConfig(LoopbackConfig());
  const int domain = TestDomain();
  // Long enough to outlast the test: the coordinator is killed at its end.
  const std::string config = WriteConfig(dir_, "late", 1, "reassign_bound_s: 1 no_worker_timeout_s: 60", 1000);
  Process w1(WorkerCommand(domain, {"--worker-id", "w1"}), dir_ / "w1.log");
  Process w2(WorkerCommand(domain, {"--worker-id", "w2"}), dir_ / "w2.log");
  const std::string out = dir_ / "runs/late";
  Process coordinator(TrainCommand(config, out, domain), dir_ / "coordinator.log");
  const dds::RunDefinitionMsg run = PublishedRun(domain, seconds(30));
  ASSERT_FALSE(run.run_id.empty()) << ReadText(dir_ / "coordinator.log");
  HistoryForger forger(domain);
  forger.Forge(run.run_id);
  ASSERT_TRUE(WaitFor([&] { return GenerationsDone(out) >= 5; }, seconds(60))) << ReadText(dir_ / "coordinator.log");

  StartDashboard();   // late: after the 5th generation
  const std::string id = "dds/" + run.run_id;
  const auto run_json = [&] { return GetJson("/api/run?id=" + QueryValue(id)); };
  json live;
  // The curve's history comes at once; the workers' statuses with their next one.
  ASSERT_TRUE(WaitFor([&] { return !(live = run_json()).is_null() && live["curve"].size() >= 6 &&
                                   live["workers"].size() == 2; }, seconds(20)))
      << ReadText(dir_ / "dashboard.log") << live.dump();
  // The live curve is the run's own rows (its checkpoint's, as the folder view reads them).
  const json folder = GetJson("/api/run?id=folder%2Flate");
  ASSERT_FALSE(folder.is_null());
  const std::size_t common = std::min(live["curve"].size(), folder["curve"].size());
  ASSERT_GE(common, 5u);
  for (std::size_t i = 0; i < common; ++i) EXPECT_EQ(live["curve"][i], folder["curve"][i]) << i;

  for (const json& point : live["curve"]) EXPECT_LT(point["max"].get<double>(), 100) << "a forged value";
  ASSERT_EQ(live["workers"].size(), 2u) << live["workers"].dump();
  EXPECT_EQ(live["run"]["status"], "running");

  // Its network and a replay while it trains, from the folder its run.json names.
  const json network = GetJson("/api/network?id=" + QueryValue(id));
  ASSERT_FALSE(network.is_null()) << Get("/api/network?id=" + QueryValue(id))->body;
  EXPECT_EQ(network["file"], "gen0_best.textproto");
  const json replay = GetJson("/api/replay?id=" + QueryValue(id) + "&shot=1");
  ASSERT_FALSE(replay.is_null()) << Get("/api/replay?id=" + QueryValue(id) + "&shot=1")->body;
  EXPECT_GT(replay["frames"].size(), 0u);
  EXPECT_FALSE(std::filesystem::exists(out + "/summary.json")) << "the run is still training";

  const std::string url = "http://127.0.0.1:" + std::to_string(port_) + "/run?id=" + QueryValue(id) + "&shot=1";
  int drawn = static_cast<int>(live["curve"].size());
  if (browser) {
    const std::string first = RenderedPage(dir_, url, "render_1");
    EXPECT_EQ(Attribute(Tag(first, "network"), "data-total"), std::to_string(network["graph"]["node_count"].get<int>()))
        << TextOf(first, "network-message");
    EXPECT_EQ(Attribute(Tag(first, "field"), "data-frames"), std::to_string(replay["frames"].size()))
        << TextOf(first, "replay-message");
    const std::string curve = Tag(first, "curve");
    EXPECT_EQ(Attribute(curve, "data-first"), "0") << curve;
    drawn = std::stoi("0" + Attribute(curve, "data-count"));
    EXPECT_GE(drawn, 6) << curve;
    const double highest = std::stod("0" + Attribute(curve, "data-highest"));
    EXPECT_GT(highest, 0);
    EXPECT_LT(highest, 100) << "a forged value on the curve";
    EXPECT_NE(first.find("<tr data-id=\"w1\" class=\"alive\">"), std::string::npos) << Tag(first, "workers");
    EXPECT_NE(first.find("<tr data-id=\"w2\" class=\"alive\">"), std::string::npos);
    EXPECT_EQ(AliveWorkers(first), 2);
    EXPECT_EQ(TextOf(first, "field-status"), "running");
  }

  // The curve gains points while it trains (the second render shows them: one render less).
  ASSERT_TRUE(WaitFor([&] { const json r = run_json(); return !r.is_null() && int(r["curve"].size()) > drawn; },
                      seconds(30)));

  // A killed worker and a killed coordinator: both end by lease (3 s).
  w2.Signal(SIGKILL);
  coordinator.Signal(SIGKILL);
  ASSERT_TRUE(WaitFor(
      [&] {
        const json r = run_json();
        if (r.is_null() || r["run"]["status"] != "lost") return false;
        for (const json& w : r["workers"])
          if (w["id"] == "w2" && w["alive"] == true) return false;
        return true;
      },
      seconds(15)))
      << run_json().dump();
  if (!browser) GTEST_SKIP() << "checked through the JSON only: " << kChromium << " is not installed";
  const std::string second = RenderedPage(dir_, url, "render_2");
  EXPECT_GT(std::stoi("0" + Attribute(Tag(second, "curve"), "data-count")), drawn) << Tag(second, "curve");
  EXPECT_EQ(TextOf(second, "field-status"), "lost");
  EXPECT_EQ(AliveWorkers(second), 1);
  EXPECT_NE(second.find("<tr data-id=\"w1\" class=\"alive\">"), std::string::npos);
  EXPECT_NE(second.find("<tr data-id=\"w2\" class=\"gone\">"), std::string::npos) << Tag(second, "workers");
  EXPECT_LT(std::stod("0" + Attribute(Tag(second, "curve"), "data-highest")), 100);
}

// What the dashboard reads off the domain, malformed, from a participant that is not the
// run's: progress records and generations under the run's id with bytes that are not UTF-8,
// numbers that are not finite, negative and huge generations; records and generations of
// runs whose ids are not UTF-8 or empty; statuses under the worker's id (an impostor) and
// under ids that are not UTF-8, with negative counts. The same kinds `monitor` is shown
// (RogueParticipantTest) and the coordinator drops (MalformedSamplesTest).
struct MalformedWriter {
  explicit MalformedWriter(int domain) : participant(dds::CreateParticipant(domain)) {
    const dds_entity_t p = participant.get();
    progress_topic = dds::CreateTopic(p, dds::TopicKind::kProgress);
    generation_topic = dds::CreateTopic(p, dds::TopicKind::kGeneration);
    status_topic = dds::CreateTopic(p, dds::TopicKind::kWorkerStatus);
    progress = dds::CreateWriter(p, progress_topic.get(), dds::TopicKind::kProgress);
    generation = dds::CreateWriter(p, generation_topic.get(), dds::TopicKind::kGeneration);
    status = dds::CreateWriter(p, status_topic.get(), dds::TopicKind::kWorkerStatus);
  }

  void Write(const std::string& run_id) {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const std::string garbage = "\xff\xfe\xc3(\xed\xa0\x80 \x01";
    for (const std::string& id : {run_id, garbage, std::string(), run_id + garbage}) {
      dds::Write(progress.get(), dds::Progress{.run_id = id, .name = "forged " + garbage, .phase = garbage,
                                               .generation = -5, .generations = std::numeric_limits<int>::max(),
                                               .best = nan, .mean = inf, .min = -inf, .evaluations_done = UINT64_MAX,
                                               .elapsed_s = -inf, .eta_s = nan, .message = std::string(4096, '\xff')});
      for (int g : {-1, 0, 3, std::numeric_limits<int>::max()})
        dds::Write(generation.get(), dds::GenerationMsg{.run_id = id, .generation = g, .phase = garbage,
                                                        .best = g == 3 ? 1e300 : nan, .mean = inf, .min = -inf,
                                                        .evaluations = UINT64_MAX});
    }
    for (const std::string& worker : {std::string("w1"), garbage, std::string()})
      dds::Write(status.get(), dds::WorkerStatusMsg{.worker_id = worker, .host = "forged " + garbage, .pid = -1,
                                                    .threads = -8, .capacity = std::numeric_limits<int>::min(),
                                                    .in_hand = -3, .tasks_done = UINT64_MAX,
                                                    .build_fingerprint = garbage, .protocol_version = -1,
                                                    .drops = garbage});
  }

  dds::Entity participant, progress_topic, generation_topic, status_topic, progress, generation, status;
};

// Whether every string in `value` is the text the run or the worker wrote: no forged text.
bool Forged(const json& value) {
  const std::string text = value.dump();
  return text.find("forged") != std::string::npos;
}

TEST_F(DashboardTest, MalformedSamplesOnItsTopicsLeaveItAnsweringAndTheRunAsItIs) {
  dds::SelectDdsConfig(LoopbackConfig());
  const int domain = TestDomain();
  StartDashboard();
  const std::string config = WriteConfig(dir_, "sturdy", 1, "reassign_bound_s: 1", 12);
  Process worker(WorkerCommand(domain, {"--worker-id", "w1"}), dir_ / "w1.log");
  const std::string out = dir_ / "runs/sturdy";
  Process coordinator(TrainCommand(config, out, domain), dir_ / "coordinator.log");
  std::string id;
  ASSERT_TRUE(WaitFor([&] { return !(id = LiveId("sturdy")).empty(); }, seconds(30))) << ReadText(dir_ / "dashboard.log");
  const auto run_json = [&] { return GetJson("/api/run?id=" + QueryValue(id)); };
  json before;
  ASSERT_TRUE(WaitFor([&] { return !(before = run_json()).is_null() && before["workers"].size() == 1; }, seconds(20)));
  const json honest_worker = before["workers"][0];

  MalformedWriter rogue(domain);
  for (int round = 0; round < 3; ++round) {
    rogue.Write(id.substr(4));   // "dds/<run id>"
    // Answering all the while, in JSON (the bytes that are not UTF-8 replaced, not passed on).
    const auto runs = Get("/api/runs");
    ASSERT_TRUE(runs) << "the dashboard stopped answering";
    EXPECT_EQ(runs->status, 200);
    EXPECT_NO_THROW(json::parse(runs->body)) << runs->body.substr(0, 400);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  ASSERT_EQ(coordinator.Wait(seconds(120)), 0) << ReadText(dir_ / "coordinator.log");
  ASSERT_TRUE(dashboard_->running()) << ReadText(dir_ / "dashboard.log");

  // The run's row and curve are its own: as its summary and generations.csv say.
  const json summary = Summary(out);
  json live;
  ASSERT_TRUE(WaitFor([&] { return !(live = run_json()).is_null() && live["run"]["status"] == "done"; }, seconds(10)))
      << live.dump();
  EXPECT_FALSE(Forged(live["run"])) << live["run"].dump();
  EXPECT_EQ(live["run"]["stage"], "sturdy");
  EXPECT_EQ(live["run"]["best"], summary["best_fitness"]);
  const json folder = GetJson("/api/run?id=folder%2Fsturdy");
  ASSERT_FALSE(folder.is_null());
  EXPECT_EQ(live["curve"], folder["curve"]) << "the live curve is the run's generations.csv, point for point";
  // The worker's row is its own: the impostor's status changed nothing of it.
  ASSERT_FALSE(live["workers"].empty());
  for (const json& w : live["workers"])
    if (w["id"] == "w1") {
      EXPECT_EQ(w["host"], honest_worker["host"]);
      EXPECT_EQ(w["threads"], honest_worker["threads"]);
      EXPECT_EQ(w["capacity"], honest_worker["capacity"]);
    }
  // The forged runs show as rows of their own, their text replaced where it was not UTF-8.
  const auto runs = Get("/api/runs");
  ASSERT_TRUE(runs);
  const json rows = json::parse(runs->body)["runs"];
  int forged = 0;
  for (const json& row : rows) forged += Forged(row);
  EXPECT_GE(forged, 1) << rows.dump();
  EXPECT_EQ(Row(id)["best"], summary["best_fitness"]);
  if (access(kChromium, X_OK) != 0) return;
  const std::string page = RenderedPage(dir_, "http://127.0.0.1:" + std::to_string(port_) + "/", "render_malformed");
  EXPECT_NE(page.find("<tr data-id=\"" + id + "\">"), std::string::npos) << page;
  EXPECT_NE(page.find("<tr data-id=\"folder/sturdy\">"), std::string::npos);
}

}  // namespace
}  // namespace cgnp::testing
