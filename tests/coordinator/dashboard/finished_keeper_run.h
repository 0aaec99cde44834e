#ifndef CGNP_TESTS_COORDINATOR_DASHBOARD_FINISHED_KEEPER_RUN_H_
#define CGNP_TESTS_COORDINATOR_DASHBOARD_FINISHED_KEEPER_RUN_H_

#include <filesystem>

#include "dashboard/run_folders.h"

namespace cgnp::testing {

// A finished keeper run in `dir`/keeper, as the dashboard's folder scan would find it: the
// pinned best network (tests/data/golden/keeper), trained by the keeper stage's config at
// the tiny preset (10 shots, evaluation seed 3). For the tests of the endpoints about a
// run's networks.
FolderRun FinishedKeeperRun(const std::filesystem::path& dir);

}  // namespace cgnp::testing

#endif  // CGNP_TESTS_COORDINATOR_DASHBOARD_FINISHED_KEEPER_RUN_H_
