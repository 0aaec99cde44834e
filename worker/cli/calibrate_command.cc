#include "cli/calibrate_command.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cgnp/network_io.h"
#include "cgnp/thesis_networks.h"
#include "scenarios/evaluation.h"
#include "scenarios/scenario_config.h"
#include "scenarios/scenario_types.h"
#include "scenarios/shot_scenarios.h"
#include "scenarios/target_pursuit.h"
#include "scenarios/target_rotation.h"
#include "util/input_error.h"
#include "util/flag_checks.h"
#include "util/text_proto.h"
#include "util/thread_pool.h"

namespace cgnp {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// One of the thesis's networks in one of our scenarios, and what the thesis reports for it.
// Paths are relative to the configs folder. `low`/`high` bound the target (NaN: none).
struct Case {
  std::string name;
  std::string network;
  std::string scenario;
  std::string measure;   // kFitness or a metric of the evaluation
  std::string detail;    // a second metric, printed beside it ("" for none)
  double thesis;
  std::string thesis_text;
  double low = kNone, high = kNone;
};

// The thesis's figures: Sections 7.1.4 (pursuit), 7.2.4 (rotation), 7.3.4 (defending) and
// 7.4.4 (keeper). The keeper is run three ways because the save file alone cannot say what
// Section 7.4.3 did by hand (configs/networks/appendix_d_*.textproto).
const std::vector<Case>& Cases() {
  static const std::vector<Case> cases = {
      {"fuzzy engine alone", "networks/fuzzy_pursuit.textproto", "scenarios/target_pursuit.textproto", kFitness,
       pursuit_metric::kReachedShare, 0.6539, "0.6539"},
      {ThesisNetworkOf("appendix_a_pursuit").name, ThesisNetworkOf("appendix_a_pursuit").path, "scenarios/target_pursuit.textproto", kFitness,
       pursuit_metric::kReachedShare, 0.7394, "0.7394"},
      {ThesisNetworkOf("appendix_b_rotation").name, ThesisNetworkOf("appendix_b_rotation").path, "scenarios/target_rotation.textproto",
       kFitness, rotation_metric::kFinalAngle, 12.349, "GA 12.349, HC 13.8176"},
      {ThesisNetworkOf("appendix_c_defending").name, ThesisNetworkOf("appendix_c_defending").path, "scenarios/goal_defending.textproto",
       shot_metric::kSaveRate, shot_metric::kGoals, 0.991, "0.991", 0.97},
      {ThesisNetworkOf("appendix_d_as_saved").name, ThesisNetworkOf("appendix_d_as_saved").path, "scenarios/goal_keeper_thesis.textproto",
       shot_metric::kSaveRate, shot_metric::kTimeouts, 0.91, "0.91"},
      {ThesisNetworkOf("appendix_d_with_targets").name, ThesisNetworkOf("appendix_d_with_targets").path,
       "scenarios/goal_keeper_thesis.textproto", shot_metric::kSaveRate, shot_metric::kTimeouts, 0.91, "0.91"},
      {ThesisNetworkOf("appendix_d_reduced").name, ThesisNetworkOf("appendix_d_reduced").path, "scenarios/goal_keeper_thesis.textproto",
       shot_metric::kSaveRate, shot_metric::kTimeouts, 0.91, "0.91", 0.85},
  };
  return cases;
}

// The calibration seeds: apart from the training stages' small evaluation seeds and from the
// held-out seed 1000003.
constexpr std::uint64_t kFirstSeed = 5000001, kLastSeed = 5000005;

struct CalibrateOptions {
  std::string configs;     // "": found near the executable
  std::string seeds;       // "A-B" or "A,B,C"; "": the calibration seeds
  int shots = 0;           // 0: the scenarios' own
  std::string platform;    // text of a pb::Platform, merged into every scenario
  std::string shot;        // text of a pb::ShotDistribution, merged into the goal scenarios
  std::string pursuit;     // text of a pb::TargetPursuit, merged into the pursuit scenario
  std::string rotation;    // text of a pb::TargetRotation, merged into the rotation scenario
  std::string only;        // a substring of the case names to run ("": all)
  int threads = 0;         // 0: the usable cores
  bool json = false;
};

std::uint64_t SeedOf(const std::string& text) {
  try {
    size_t used = 0;
    const unsigned long long v = std::stoull(text, &used);
    if (used == text.size() && text.find('-') == std::string::npos) return v;
  } catch (const std::exception&) {
  }
  throw InputError("--seeds: '" + text + "' is not a seed (expected A-B or A,B,...)");
}

std::vector<std::uint64_t> ParseSeeds(const std::string& text) {
  if (text.empty()) {
    std::vector<std::uint64_t> seeds;
    for (std::uint64_t s = kFirstSeed; s <= kLastSeed; ++s) seeds.push_back(s);
    return seeds;
  }
  if (const auto dash = text.find('-'); dash != std::string::npos) {
    const std::uint64_t a = SeedOf(text.substr(0, dash)), b = SeedOf(text.substr(dash + 1));
    if (b < a || b - a >= 1000) throw InputError("--seeds: " + text + ": give at most 1000 seeds, low-high");
    std::vector<std::uint64_t> seeds;
    for (std::uint64_t s = a; s <= b; ++s) seeds.push_back(s);
    return seeds;
  }
  std::vector<std::uint64_t> seeds;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) seeds.push_back(SeedOf(item));
  return seeds;
}

// The configs folder: --configs, CGNP_CONFIG_DIR, or the source tree's or the installed
// copy near the executable (build/bin/../../configs, bin/../share/cgnp).
std::string ConfigsDir(const std::string& flag) {
  namespace fs = std::filesystem;
  if (!flag.empty()) return flag;
  if (const char* dir = std::getenv("CGNP_CONFIG_DIR"); dir && *dir) return dir;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error).parent_path();
  for (const fs::path& candidate : {exe / "../../configs", exe / "../share/cgnp"})
    if (fs::is_directory(candidate / "thesis")) return candidate.lexically_normal().string();
  throw InputError("--configs: no configs folder found near " + exe.string() + "; give --configs DIR");
}

template <typename Message>
Message Override(const std::string& text, const std::string& flag) {
  Message message;
  ParseTextProto(text, flag, &message);
  return message;
}

// The case's scenario with the overrides merged in, resolved again so that a value out of
// range is an input error naming the flag.
pb::Scenario ScenarioFor(const Case& c, const CalibrateOptions& o, const std::string& dir) {
  pb::Scenario s = LoadScenario(dir + "/" + c.scenario);
  const ScenarioType* type = FindScenarioType(s.kind_case());   // resolved: one is set
  s.mutable_platform()->MergeFrom(Override<pb::Platform>(o.platform, "--platform"));
  const auto shot = Override<pb::ShotDistribution>(o.shot, "--shot");
  if (type->mutable_shot) type->mutable_shot(s)->MergeFrom(shot);
  if (type->set_shots && o.shots > 0) type->set_shots(s, o.shots);
  // --pursuit and --rotation belong to one kind each (their text is parsed only for it).
  if (s.has_target_pursuit()) s.mutable_target_pursuit()->MergeFrom(Override<pb::TargetPursuit>(o.pursuit, "--pursuit"));
  if (s.has_target_rotation()) s.mutable_target_rotation()->MergeFrom(Override<pb::TargetRotation>(o.rotation, "--rotation"));
  return ResolveScenario(s, "--platform/--shot/--pursuit/--rotation");
}

double Measure(const Evaluation& e, const std::string& name) {
  if (name.empty()) return kNone;
  if (name == kFitness) return e.fitness;
  const auto it = e.metrics.find(name);
  return it == e.metrics.end() ? kNone : it->second;
}

// What one case measured on every seed.
struct CaseResult {
  const Case* c = nullptr;
  std::vector<double> values, details;
};

double Mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? kNone : sum / v.size();
}

// Every (case, seed) evaluation, on a thread pool; results placed by index, so the output
// does not depend on the threads.
std::vector<CaseResult> RunCases(const std::vector<const Case*>& cases, const CalibrateOptions& o,
                                 const std::vector<std::uint64_t>& seeds) {
  const std::string dir = ConfigsDir(o.configs);
  std::vector<pb::Scenario> scenarios;
  std::vector<std::unique_ptr<Network>> networks;
  std::vector<CaseResult> results(cases.size());
  for (size_t i = 0; i < cases.size(); ++i) {
    scenarios.push_back(ScenarioFor(*cases[i], o, dir));
    networks.push_back(LoadNetwork(dir + "/" + cases[i]->network));
    results[i] = {cases[i], std::vector<double>(seeds.size()), std::vector<double>(seeds.size())};
  }
  {
    ThreadPool pool(ThreadsOrUsableCores(o.threads));
    for (size_t i = 0; i < cases.size(); ++i)
      for (size_t k = 0; k < seeds.size(); ++k)
        pool.Submit([&, i, k] {
          const Evaluation e = Evaluate(networks[i].get(), scenarios[i], seeds[k]);
          results[i].values[k] = Measure(e, cases[i]->measure);
          results[i].details[k] = Measure(e, cases[i]->detail);
        });
    pool.Wait();
  }
  return results;
}

std::string Status(double value, double low, double high) {
  if (std::isnan(low) && std::isnan(high)) return "";
  const bool met = (std::isnan(low) || value >= low) && (std::isnan(high) || value <= high);
  return met ? "met" : "missed";
}

std::string Target(double low, double high) {
  std::ostringstream out;
  if (!std::isnan(low) && !std::isnan(high)) out << low << "-" << high;
  else if (!std::isnan(low)) out << ">= " << low;
  return out.str();
}

// A row of the output: one case, or the fuzzy/Appendix A ratio the thesis's 7.1.4 implies.
struct Row {
  std::string name, measure, thesis, target, status, detail_name;
  double mean, min, max, detail;
  std::vector<double> per_seed;
};

Row RowOf(const CaseResult& r) {
  const auto [lo, hi] = std::minmax_element(r.values.begin(), r.values.end());
  const double mean = Mean(r.values);
  return {r.c->name, r.c->measure, r.c->thesis_text, Target(r.c->low, r.c->high), Status(mean, r.c->low, r.c->high),
          r.c->detail, mean, *lo, *hi, Mean(r.details), r.values};
}

// Fuzzy / Appendix A per seed: the thesis's 0.6539 / 0.7394 = 0.884, target 0.80-0.95.
Row RatioRow(const CaseResult& fuzzy, const CaseResult& a) {
  std::vector<double> ratio;
  for (size_t k = 0; k < fuzzy.values.size(); ++k) ratio.push_back(fuzzy.values[k] / a.values[k]);
  const auto [lo, hi] = std::minmax_element(ratio.begin(), ratio.end());
  const double mean = Mean(ratio);
  return {"fuzzy / Appendix A", "fitness ratio", "0.884", Target(0.80, 0.95), Status(mean, 0.80, 0.95), "",
          mean, *lo, *hi, kNone, ratio};
}

std::vector<Row> RowsOf(const std::vector<CaseResult>& results) {
  std::vector<Row> rows;
  const CaseResult* fuzzy = nullptr;
  for (const CaseResult& r : results) {
    rows.push_back(RowOf(r));
    if (r.c == &Cases()[0]) fuzzy = &r;
    if (r.c == &Cases()[1] && fuzzy) rows.push_back(RatioRow(*fuzzy, r));
  }
  return rows;
}

std::string Number(double v) {
  if (std::isnan(v)) return "";
  std::ostringstream out;
  out << std::fixed << std::setprecision(std::fabs(v) >= 100 ? 1 : 4) << v;
  return out.str();
}

std::string SeedsText(const std::vector<std::uint64_t>& seeds) {
  std::ostringstream out;
  for (size_t k = 0; k < seeds.size(); ++k) out << (k ? "," : "") << seeds[k];
  return out.str();
}

std::string Table(const std::vector<Row>& rows, const CalibrateOptions& o, const std::vector<std::uint64_t>& seeds) {
  std::ostringstream out;
  out << "calibration: seeds " << SeedsText(seeds) << "; shots " << (o.shots > 0 ? std::to_string(o.shots) : "as the scenario")
      << "; platform {" << o.platform << "}; shot {" << o.shot << "}; pursuit {" << o.pursuit << "}; rotation {" << o.rotation << "}\n\n"
      << "| network | measure | ours (mean) | min | max | detail | thesis | target | |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Row& r : rows)
    out << "| " << r.name << " | " << r.measure << " | " << Number(r.mean) << " | " << Number(r.min) << " | "
        << Number(r.max) << " | " << (r.detail_name.empty() ? "" : r.detail_name + " " + Number(r.detail)) << " | "
        << r.thesis << " | " << r.target << " | " << r.status << " |\n";
  return out.str();
}

nlohmann::json JsonNumber(double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); }

std::string Json(const std::vector<Row>& rows, const CalibrateOptions& o, const std::vector<std::uint64_t>& seeds) {
  nlohmann::json out = {{"seeds", seeds}, {"shots", o.shots}, {"platform", o.platform}, {"shot", o.shot},
                        {"pursuit", o.pursuit}, {"rotation", o.rotation}, {"rows", nlohmann::json::array()}};
  for (const Row& r : rows) {
    nlohmann::json per_seed = nlohmann::json::array();
    for (double v : r.per_seed) per_seed.push_back(JsonNumber(v));
    out["rows"].push_back({{"network", r.name}, {"measure", r.measure}, {"mean", JsonNumber(r.mean)},
                           {"min", JsonNumber(r.min)}, {"max", JsonNumber(r.max)}, {"per_seed", per_seed},
                           {"detail", r.detail_name}, {"detail_mean", JsonNumber(r.detail)},
                           {"thesis", r.thesis}, {"target", r.target}, {"status", r.status}});
  }
  return out.dump(2) + "\n";
}

// Whether `name` contains one of the comma-separated parts of `only`.
bool Matches(const std::string& name, const std::string& only) {
  std::stringstream in(only);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty() && name.find(part) != std::string::npos) return true;
  return false;
}

std::vector<const Case*> Chosen(const std::string& only) {
  std::vector<const Case*> cases;
  for (const Case& c : Cases())
    if (only.empty() || Matches(c.name, only)) cases.push_back(&c);
  if (cases.empty()) throw InputError("--only: '" + only + "' names no case");
  return cases;
}

int RunCalibrate(const CalibrateOptions& o) {
  const std::vector<std::uint64_t> seeds = ParseSeeds(o.seeds);
  const std::vector<Row> rows = RowsOf(RunCases(Chosen(o.only), o, seeds));
  std::cout << (o.json ? Json(rows, o, seeds) : Table(rows, o, seeds)) << std::flush;
  return 0;
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, Command& chosen) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand("calibrate", "The thesis's networks in our scenarios beside the thesis's figures");
  cmd->add_option("--seeds", o->seeds, "Calibration seeds, A-B or A,B,... (default 5000001-5000005)");
  cmd->add_option("--shots", o->shots, "Shots per goal scenario (default: the scenario's, 1000)")->check(CLI::Range(1, 10000000));
  cmd->add_option("--platform", o->platform, "Platform override, protobuf text ('robot_acceleration_mm_s2: 100000')");
  cmd->add_option("--shot", o->shot, "Shot distribution override for the goal scenarios ('max_speed_mm_s: 700')");
  cmd->add_option("--pursuit", o->pursuit, "Target pursuit override ('time_limit_s: 30')");
  cmd->add_option("--rotation", o->rotation, "Target rotation override ('time_limit_s: 20')");
  cmd->add_option("--only", o->only, "Run only the networks whose name contains one of these, comma-separated ('fuzzy,pursuit')");
  cmd->add_option("--threads", o->threads, "Threads (default: the usable cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--configs", o->configs, "The configs folder (default: found near the executable)");
  cmd->add_flag("--json", o->json, "Print JSON instead of a table");
  cmd->callback([o, &chosen] { chosen = [o] { return RunCalibrate(*o); }; });
}

}  // namespace cgnp
