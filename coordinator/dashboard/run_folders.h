#ifndef CGNP_COORDINATOR_DASHBOARD_RUN_FOLDERS_H_
#define CGNP_COORDINATOR_DASHBOARD_RUN_FOLDERS_H_

#include <cstddef>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "run_outputs/generations_csv.h"
#include "run_outputs/run_identity.h"
#include "run_outputs/summary.h"

namespace cgnp {

// A training run's output folder as the dashboard shows it, read through run_outputs/ (the
// owner of the formats). A finished run has summary.json and generations.csv; one under way
// (or whose coordinator died) only checkpoint.pb, whose rows are generations.csv so far.
struct FolderRun {
  std::string name = {};                    // the folder relative to --runs; --runs's own name for itself
  std::string dir = {};
  std::optional<RunSummary> summary = {};   // once the run ended
  std::optional<RunIdentity> identity = {}; // run.json: its DDS run id and config, from its start
  std::vector<GenerationRow> rows = {};     // generations.csv, else the checkpoint's rows
  // From the checkpoint, for a run without a summary.
  std::string checkpoint_phase = {};        // "ga" or "hill_climbing"
  int checkpoint_generation = -1;           // GA generations done
  double checkpoint_seconds = 0;            // training time up to the checkpoint
  std::string error = {};                   // why a file could not be read: shown, never fatal
};

// Whether `dir` holds a run: a summary.json, a checkpoint.pb or a run.json.
bool IsRunFolder(const std::filesystem::path& dir);

// Reads the run in `dir`, named `name`. A file that cannot be read (half a run, another
// program's file, a newer schema) leaves `error` set and what could be read.
FolderRun ReadRunFolder(const std::string& name, const std::filesystem::path& dir);

// The run folders below `root` (itself included), at most kRunFolderDepth folders down (a
// pipeline's stage/seed_<S> from a folder of pipelines) and kMaxRunFolders in all, sorted;
// symbolic links to folders are not followed, unreadable folders skipped. A missing `root`
// has none.
inline constexpr int kRunFolderDepth = 4;
inline constexpr std::size_t kMaxRunFolders = 1000;

std::vector<std::filesystem::path> FindRunFolders(const std::filesystem::path& root);

// The runs below a --runs folder, read again only when one of a run's files changed (size
// or time), so that polling a folder of long runs, whose checkpoints hold every result so
// far, costs a directory walk. Safe to call from several threads.
class RunFolders {
 public:
  explicit RunFolders(std::filesystem::path root);

  std::vector<FolderRun> Scan();

 private:
  struct Cached {
    std::string stamp;   // the sizes and times of the run's files when read
    FolderRun run;
  };

  std::filesystem::path root_;
  std::mutex mutex_;
  std::map<std::string, Cached> cache_;   // by folder
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_RUN_FOLDERS_H_
