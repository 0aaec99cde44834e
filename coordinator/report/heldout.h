#ifndef CGNP_COORDINATOR_REPORT_HELDOUT_H_
#define CGNP_COORDINATOR_REPORT_HELDOUT_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "proto/network.pb.h"
#include "proto/scenario.pb.h"
#include "report/stage.h"

namespace cgnp::report {

// A seed no training run uses (their evaluation seeds are small), and the shots of a goal
// stage's held-out evaluation (the thesis's 1000).
inline constexpr std::uint64_t kDefaultHeldoutSeed = 1000003;
inline constexpr int kHeldoutShots = 1000;
// A keeper that is never reset plays its shots as one episode: stuck once, it misses the
// rest, so one seed judges one start. Held out, its 1000 shots are five episodes of 200, each
// from a start of its own (the thesis's Appendix D saves 1.0% on seed 1000003 as one episode
// and 79.8-97.4% on the next nine seeds).
inline constexpr int kHeldoutEpisodeShots = 200;

// The ladder of what training produced, in order: the template as written, the best of
// generation 0, the GA's best (before hill climbing), the final network (best.textproto).
inline constexpr const char* kLadderKeys[] = {"template", "gen0_best", "ga_best", "trained"};

// One controller of the held-out comparison: its key in heldout.json and its file; the
// template is built from `network` (the plan's network, resolved as training resolves it),
// `path` then only names it.
struct HeldoutController {
  std::string key;    // a kLadderKeys entry, "pong_keeper", "still_keeper", "fuzzy_pursuit", ...
  std::string path;
  std::optional<pb::Network> network;
};

// The ladder of a run folder `dir` without the template: gen0_best and ga_best when their
// files exist (folders of older versions lack them), then trained; each key prefixed with
// `key_prefix` ("" for the stage's own, "seed_4/" for a seed's).
std::vector<HeldoutController> RunControllers(const std::string& dir, const std::string& key_prefix = "");

// The references the stage is set beside, from `configs_dir` (configs/): goal stages the
// Pong keeper and the still keeper, the keeper stages also the hand-designed top layer that
// goes home between shots (networks/keeper_home.textproto, over the pipeline's stages), then
// the thesis's network in our world (Goal Defending
// Appendix C, the keeper stages Appendix D reduced, docs/CALIBRATION.md), loaded from the
// path cgnp-worker calibrate uses (cgnp/thesis_networks.h); Target Pursuit the
// genetic-fuzzy engine alone, Target Rotation the thesis's Appendix B.
std::vector<HeldoutController> ReferenceControllers(Stage stage, const std::string& configs_dir);

// Whether `key` names one of the thesis's own networks (rows "thesis's network, in our world").
bool IsThesisNetwork(const std::string& key);

// The held-out scenario: the stage's resolved scenario, with kHeldoutShots shots for a
// scenario with shots (the goal stages'), in episodes of kHeldoutEpisodeShots for a keeper
// (the same episodes whatever episodes it trained in), and the outcome rule of `judged` (the
// stage's scenario without its preset's settings: a preset changes how a stage trains,
// never how it is judged, whatever rule a preset trains under).
pb::Scenario HeldoutScenario(const pb::Scenario& scenario, const pb::Scenario& judged);

// A Goal Defending result `m` (heldout.json's metrics) as the thesis's rule, a save at the
// first touch, scores it: under STRICT the touched shots that still ended in the goal
// (touched_then_scored) become saves, exactly, since every shot has a world of its own. A
// result without touched_then_scored (scored under the thesis's rule) comes back as it is.
nlohmann::json UnderThesisRule(nlohmann::json m);

// The metrics heldout.json keeps for a scenario, in order (fitness comes first, always):
// its type's heldout_metrics.
std::vector<std::string> HeldoutMetrics(const pb::Scenario& scenario);

// A stage's main held-out figure, as its scenario type says (ScenarioType::main_rate): the
// save rate for goal scenarios (a share, shown in percent, its differences in percentage
// points), fitness otherwise. Every main figure is better higher.
struct MainFigure {
  std::string metric;
  bool rate = false;
};
MainFigure MainFigureOf(const pb::Scenario& scenario);

// The figures the seed comparisons are judged on: the main one, then, for a rate, the
// fitness too (the objective training maximises: a template that already saves every shot
// can only be beaten there).
std::vector<MainFigure> JudgedFiguresOf(const pb::Scenario& scenario);

// Evaluates every controller in `scenario` (HeldoutScenario) with `seed`, on a pool of at most
// UsableCores() threads, and returns per controller, in order, {"fitness", metrics...}.
// Every network is loaded first: throws InputError naming a controller file that does not load.
std::vector<nlohmann::json> EvaluateControllers(const pb::Scenario& scenario,
                                                const std::vector<HeldoutController>& controllers, std::uint64_t seed);

// heldout.json's object: {"stage", "scenario" (its type's name), "seed", its size
// ({"shots": 1000}, ScenarioType's `size`), and per controller key its result}.
nlohmann::json HeldoutJson(Stage stage, const pb::Scenario& scenario, std::uint64_t seed,
                           const std::vector<HeldoutController>& controllers, const std::vector<nlohmann::json>& results);

}  // namespace cgnp::report

#endif  // CGNP_COORDINATOR_REPORT_HELDOUT_H_
