#ifndef CGNP_COORDINATOR_RUN_OUTPUTS_RUN_IDENTITY_H_
#define CGNP_COORDINATOR_RUN_OUTPUTS_RUN_IDENTITY_H_

#include <string>

namespace cgnp {

// run.json in a run folder: what the run is, written (through a temporary file and a rename)
// when `train` starts, before generation 0, and again when it resumes (a resumed run
// publishes under a new run id). summary.json says the same only once the run ends; this is
// for readers of a run still training: the dashboard finds a live run's folder by its run id
// and loads the scenario it trains on (LoadTrainingScenario of config_path and preset).
//
//   {"schema_version": 1, "run_id": ID, "name": N, "config_path": P, "preset": S,
//    "config_content_hash": H}
//
// run_id is the id the run publishes under on the DDS domain (cgnp_progress, cgnp_run), ""
// for an --in-process run, which publishes nothing; name is the config's name; config_path
// is absolute; preset is "" for none; config_content_hash is Hex64(Fnv1a64) of the config
// file's bytes, as summary.json's. Every key is required.
inline constexpr char kRunIdentityFile[] = "run.json";
inline constexpr int kRunIdentitySchemaVersion = 1;

struct RunIdentity {
  int schema_version = kRunIdentitySchemaVersion;
  std::string run_id = {};
  std::string name = {};
  std::string config_path = {};
  std::string preset = {};
  std::string config_content_hash = {};

  bool operator==(const RunIdentity&) const = default;
};

// Writes `identity` to `path` through a temporary file and a rename.
void WriteRunIdentity(const std::string& path, const RunIdentity& identity);

// Reads `path`. Throws InputError naming the file for one that is missing, not a JSON object,
// of a newer schema, or has a key missing, of the wrong type, or an empty config_path.
RunIdentity ReadRunIdentity(const std::string& path);

// The same, for text already read; `where` names it in errors.
RunIdentity ParseRunIdentity(const std::string& text, const std::string& where);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_RUN_OUTPUTS_RUN_IDENTITY_H_
