#include "dashboard/run_lookup.h"

#include <filesystem>

#include "cgnp/network_io.h"
#include "run_outputs/network_files.h"
#include "util/hash.h"
#include "util/text_file.h"

namespace cgnp {
namespace {

namespace fs = std::filesystem;

constexpr char kFolderPrefix[] = "folder/";

bool IsFile(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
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
  if (id.rfind("dds/", 0) == 0)
    throw Refusal{409, id + ": a live run's networks are not on the DDS domain; its folder's row (folder/...) "
                            "draws them once its coordinator writes them"};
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
  if (!run.summary)
    throw Refusal{409, run.name + ": no summary.json yet, so the config it trains (and its scenario) is not known "
                                  "until the run ends"};
  if (run.summary->config_path.empty())
    throw Refusal{409, run.name + ": summary.json names no config_path (written before schema 1)"};
  try {
    return LoadTrainingScenario(run.summary->config_path, run.summary->preset.value_or(""));
  } catch (const InputError& e) {
    throw Refusal{422, e.what()};
  }
}

bool ConfigUnchanged(const RunSummary& summary) {
  return summary.config_content_hash.empty() || Hex64(Fnv1a64(ReadFile(summary.config_path))) == summary.config_content_hash;
}

}  // namespace cgnp
