#include "run_outputs/run_identity.h"

#include <nlohmann/json.hpp>

#include "util/input_error.h"
#include "util/json_text.h"
#include "util/text_file.h"

namespace cgnp {

void WriteRunIdentity(const std::string& path, const RunIdentity& identity) {
  const nlohmann::json j = {{"schema_version", identity.schema_version},
                            {"run_id", identity.run_id},
                            {"name", identity.name},
                            {"config_path", identity.config_path},
                            {"preset", identity.preset},
                            {"config_content_hash", identity.config_content_hash}};
  WriteFileAtomically(path, JsonText(j) + "\n");
}

RunIdentity ParseRunIdentity(const std::string& text, const std::string& where) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(where + ": not a JSON object");
  RunIdentity r;
  try {
    r.schema_version = j.at("schema_version").get<int>();
    if (r.schema_version > kRunIdentitySchemaVersion)
      throw InputError(where + ": schema_version " + std::to_string(r.schema_version) + " is newer than this build's " +
                       std::to_string(kRunIdentitySchemaVersion) + "; use the coordinator that wrote it");
    r.run_id = j.at("run_id").get<std::string>();
    r.name = j.at("name").get<std::string>();
    r.config_path = j.at("config_path").get<std::string>();
    r.preset = j.at("preset").get<std::string>();
    r.config_content_hash = j.at("config_content_hash").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": " + e.what());
  }
  if (r.config_path.empty()) throw InputError(where + ": \"config_path\" is empty");
  return r;
}

RunIdentity ReadRunIdentity(const std::string& path) { return ParseRunIdentity(ReadFile(path), path); }

}  // namespace cgnp
