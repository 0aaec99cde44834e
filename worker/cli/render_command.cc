#include "cli/render_command.h"

#include <memory>
#include <string>

#include "cgnp/network_io.h"
#include "cli/eval_commands.h"
#include "render/episode_picture.h"
#include "render/field_picture.h"
#include "scenarios/evaluation.h"
#include "scenarios/scenario_config.h"
#include "sim/sensors.h"
#include "util/input_error.h"
#include "util/flag_checks.h"

namespace cgnp {
namespace {

struct RenderOptions {
  std::string network;
  std::string scenario;
  std::string out;
  std::uint64_t seed = kDefaultSeed;
  int shots = 0;   // 0: the scenario's own
  std::string platform;   // a pb::Platform's text merged into the scenario's
};

std::string FileName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

int RunRender(const RenderOptions& options) {
  if (!PictureFormatOf(options.out)) throw InputError(options.out + ": a picture must be an .svg or .png file");
  const pb::Scenario scenario = ScenarioOf(options.scenario, options.shots, options.platform);
  std::unique_ptr<Network> network = LoadNetwork(options.network);
  const RecordedEpisode episode = RecordEpisode(*network, scenario, options.seed, options.shots > 0, options.scenario);
  const PictureCaption caption = EpisodeCaption(scenario, episode, FileName(options.network), options.seed);
  WriteFieldPicture(options.out, episode.trails, caption, sim::sensing::KeeperLineX(PlatformOf(scenario)));
  return 0;
}

}  // namespace

void AddRenderCommand(CLI::App& app, Command& chosen) {
  auto render = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Draw the field and an episode of a scenario (.svg or .png)");
  cmd->add_option("--network", render->network, "Network file (text format or thesis XML)")->required();
  cmd->add_option("--scenario", render->scenario, "Scenario file (configs/scenarios/*.textproto)")->required();
  cmd->add_option("--out", render->out, "Picture to write, FILE.svg or FILE.png (written whole or not at all)")
      ->required();
  cmd->add_option("--seed", render->seed, "Seed of the scenario's random draws (default 0)")->check(UnsignedInteger64());
  cmd->add_option("--shots", render->shots,
                  "Number of shots, evaluated and drawn (goal scenarios only; default: the scenario's, "
                  "the first 10 drawn)")
      ->check(CLI::Range(1, 10000000));
  AddPlatformOption(*cmd, render->platform);
  cmd->callback([render, &chosen] { chosen = [render] { return RunRender(*render); }; });
}

}  // namespace cgnp
