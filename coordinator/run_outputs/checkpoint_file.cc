#include "run_outputs/checkpoint_file.h"

#include "util/input_error.h"
#include "util/text_file.h"

namespace cgnp {

void WriteCheckpoint(const std::string& path, const pb::Checkpoint& checkpoint) {
  WriteFileAtomically(path, checkpoint.SerializeAsString());
}

pb::Checkpoint ReadAnyCheckpoint(const std::string& path) {
  pb::Checkpoint c;
  if (!c.ParseFromString(ReadFile(path))) throw InputError(path + ": not a checkpoint");
  return c;
}

pb::Checkpoint ReadCheckpoint(const std::string& path, const std::string& config_hash) {
  pb::Checkpoint c = ReadAnyCheckpoint(path);
  if (c.config_hash() != config_hash)
    throw InputError(path + ": belongs to another config or seed (hash " + c.config_hash() + ", this run " +
                     config_hash + "); use --force to start over");
  return c;
}

std::vector<GenerationRow> CheckpointRows(const pb::Checkpoint& checkpoint, const std::string& where) {
  std::vector<GenerationRow> rows;
  for (const std::string& line : checkpoint.csv_rows())
    rows.push_back(ParseGenerationRow(line, where + ": csv_rows[" + std::to_string(rows.size()) + "]"));
  return rows;
}

}  // namespace cgnp
