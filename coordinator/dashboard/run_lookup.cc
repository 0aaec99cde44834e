#include "dashboard/run_lookup.h"

#include <filesystem>

#include "cgnp/network_io.h"
#include "run_outputs/network_files.h"
#include "run_outputs/run_identity.h"
#include "util/hash.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

namespace fs = std::filesystem;

bool IsFile(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

// The folder whose run.json names live run `id` ("dds/<run id>"); the first, by name, should
// a copied folder name it too.
const FolderRun& LiveRunFolder(const DashboardView& view, const std::string& id) {
  const std::string run_id = id.substr(sizeof kDdsPrefix - 1);
  for (const FolderRun& run : view.folders)
    if (!run_id.empty() && run.identity && run.identity->run_id == run_id) return run;
  throw Refusal{409, id + ": no folder below --runs has this run's run.json, and a live run's networks are not on "
                          "the DDS domain: start the dashboard with --runs at the run's output folder (or one above it)"};
}

// What the run trains: summary.json's config once the run ended, else run.json's (written
// when it starts, so a run still training has it).
struct TrainedConfig {
  std::string path, preset, content_hash;
};

TrainedConfig ConfigOfRun(const FolderRun& run) {
  if (run.summary && !run.summary->config_path.empty())
    return {run.summary->config_path, run.summary->preset.value_or(""), run.summary->config_content_hash};
  if (run.identity) return {run.identity->config_path, run.identity->preset, run.identity->config_content_hash};
  if (run.summary) throw Refusal{409, run.name + ": summary.json names no config_path (written before schema 1)"};
  throw Refusal{409, run.name + ": neither summary.json nor " + kRunIdentityFile + " (a coordinator older than " +
                         kRunIdentityFile + " writes the config it trains only when the run ends)"};
}

}  // namespace

HttpResponse JsonError(int status, const std::string& message) {
  return {status, "application/json", JsonText(nlohmann::json{{"error", message}}, 0)};
}

std::string QueryParam(const HttpRequest& request, const std::string& key) {
  const auto it = request.query.find(key);
  return it == request.query.end() ? "" : it->second;
}

const FolderRun& FindFolderRun(const DashboardView& view, const std::string& id) {
  if (id.rfind(kDdsPrefix, 0) == 0) return LiveRunFolder(view, id);
  if (id.rfind(kFolderPrefix, 0) == 0) {
    const std::string name = id.substr(sizeof kFolderPrefix - 1);
    for (const FolderRun& run : view.folders)
      if (run.name == name) return run;
  }
  throw Refusal{404, "no run " + id};
}

std::vector<std::string> NetworkFiles(const FolderRun& run) {
  std::vector<std::string> files;
  for (const char* file : {kBestNetworkFile, kGaBestNetworkFile, kGen0BestNetworkFile})
    if (IsFile(fs::path(run.dir) / file)) files.push_back(file);
  return files;
}

std::string ChooseNetworkFile(const FolderRun& run, const std::string& network) {
  if (network.empty()) {
    const std::vector<std::string> files = NetworkFiles(run);
    if (files.empty()) throw Refusal{409, run.name + ": no network yet (" + kGen0BestNetworkFile + " comes after generation 0)"};
    return files.front();
  }
  if (network.find('/') != std::string::npos || network.front() == '.')
    throw Refusal{400, "network=" + network + ": a file name in the run's folder, without folders"};
  if (!IsFile(fs::path(run.dir) / network)) throw Refusal{404, run.name + ": no network file " + network};
  return network;
}

std::unique_ptr<Network> LoadRunNetwork(const FolderRun& run, const std::string& file) {
  try {
    return LoadNetwork((fs::path(run.dir) / file).string());
  } catch (const InputError& e) {
    throw Refusal{422, e.what()};
  }
}

std::uint64_t WholeNumber(const std::string& key, const std::string& text, std::uint64_t max) {
  if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos)
    throw Refusal{400, key + "=" + text + ": not a whole number"};
  if (text.size() == 20 && text > "18446744073709551615") throw Refusal{400, key + "=" + text + ": too large"};
  const unsigned long long value = std::stoull(text);
  if (value > max) throw Refusal{400, key + "=" + text + ": at most " + std::to_string(max)};
  return value;
}

TrainingScenario RunScenario(const FolderRun& run) {
  const TrainedConfig config = ConfigOfRun(run);
  try {
    return LoadTrainingScenario(config.path, config.preset);
  } catch (const InputError& e) {
    throw Refusal{422, e.what()};
  }
}

bool ConfigUnchanged(const FolderRun& run) {
  const TrainedConfig config = ConfigOfRun(run);
  return config.content_hash.empty() || Hex64(Fnv1a64(ReadFile(config.path))) == config.content_hash;
}

}  // namespace cgnp
