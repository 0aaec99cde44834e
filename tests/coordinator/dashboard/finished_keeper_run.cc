#include "finished_keeper_run.h"

#include "command_runner.h"

namespace cgnp::testing {

FolderRun FinishedKeeperRun(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir / "keeper");
  std::filesystem::copy_file(Source("tests/data/golden/keeper/best.textproto"), dir / "keeper/best.textproto");
  FolderRun run;
  run.name = "keeper";
  run.dir = dir / "keeper";
  run.summary = RunSummary{};
  run.summary->status = "done";
  run.summary->config_path = Source("configs/stages/keeper.textproto");
  run.summary->preset = "tiny";
  return run;
}

}  // namespace cgnp::testing
