#include "dashboard/run_folders.h"

#include <algorithm>
#include <system_error>

#include "run_outputs/checkpoint_file.h"
#include "util/input_error.h"

namespace cgnp {
namespace fs = std::filesystem;
namespace {

bool IsFile(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

// What changes when the trainer replaces one of the run's files (each written through a
// temporary file and a rename): its size or its time.
std::string Stamp(const fs::path& dir) {
  std::string stamp;
  for (const char* file : {kSummaryFile, kGenerationsFile, kCheckpointFile, kRunIdentityFile}) {
    std::error_code error;
    const auto size = fs::file_size(dir / file, error);
    const auto time = fs::last_write_time(dir / file, error);
    stamp += error ? "-;" : std::to_string(size) + "@" + std::to_string(time.time_since_epoch().count()) + ";";
  }
  return stamp;
}

void ReadCheckpointInto(FolderRun& run, const fs::path& path, bool take_rows) {
  const pb::Checkpoint c = ReadAnyCheckpoint(path.string());
  run.checkpoint_phase = c.phase();
  run.checkpoint_generation = c.generation();
  run.checkpoint_seconds = c.training_seconds();
  if (take_rows) run.rows = CheckpointRows(c, path.string());
}

}  // namespace

bool IsRunFolder(const fs::path& dir) {
  return IsFile(dir / kSummaryFile) || IsFile(dir / kCheckpointFile) || IsFile(dir / kRunIdentityFile);
}

FolderRun ReadRunFolder(const std::string& name, const fs::path& dir) {
  FolderRun run;
  run.name = name;
  run.dir = dir.string();
  try {
    if (IsFile(dir / kSummaryFile)) run.summary = ReadSummary((dir / kSummaryFile).string());
    const bool have_csv = IsFile(dir / kGenerationsFile);
    if (have_csv) run.rows = ReadGenerations((dir / kGenerationsFile).string());
    // A finished run's checkpoint adds nothing its summary and generations.csv do not say.
    if ((!run.summary || !have_csv) && IsFile(dir / kCheckpointFile))
      ReadCheckpointInto(run, dir / kCheckpointFile, !have_csv);
    if (IsFile(dir / kRunIdentityFile)) run.identity = ReadRunIdentity((dir / kRunIdentityFile).string());
  } catch (const InputError& e) {
    run.error = e.what();
  }
  return run;
}

std::vector<fs::path> FindRunFolders(const fs::path& root) {
  std::vector<fs::path> found;
  std::error_code error;
  if (!fs::is_directory(root, error)) return found;
  if (IsRunFolder(root)) found.push_back(root);
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, error);
  for (; !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    if (found.size() >= kMaxRunFolders) break;
    if (it.depth() + 1 >= kRunFolderDepth) it.disable_recursion_pending();   // depth 0: a child of root
    std::error_code type_error;
    if (it->is_symlink(type_error) || !it->is_directory(type_error)) continue;
    if (IsRunFolder(it->path())) found.push_back(it->path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

// Absolute and without a trailing slash, so that the root's own name is its last component.
RunFolders::RunFolders(fs::path root) : root_(fs::absolute(root).lexically_normal()) {
  if (!root_.has_filename()) root_ = root_.parent_path();
}

std::vector<FolderRun> RunFolders::Scan() {
  std::vector<FolderRun> runs;
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, Cached> seen;
  for (const fs::path& dir : FindRunFolders(root_)) {
    const std::string stamp = Stamp(dir);
    auto it = cache_.find(dir.string());
    if (it == cache_.end() || it->second.stamp != stamp) {
      const fs::path relative = dir.lexically_relative(root_);
      const std::string name = relative == "." ? root_.filename().string() : relative.string();
      it = cache_.insert_or_assign(dir.string(), Cached{stamp, ReadRunFolder(name, dir)}).first;
    }
    runs.push_back(it->second.run);
    seen.insert(*it);
  }
  cache_ = std::move(seen);   // forget folders that went
  return runs;
}

}  // namespace cgnp
