#include "dds/messages.h"

#include "dds/entity.h"
#include "dds/message_conversion.h"

namespace cgnp::dds {
namespace {

void CheckWrite(dds_return_t rc) { Check(rc, "writing a DDS sample"); }

// Samples without data (instance state changes): kept for keyed topics whose liveliness
// matters, dropped for the others.
enum class StateChanges { kKeep, kDrop };

// Takes every available sample of `reader` as generated structs and converts each with
// FromIdl.
template <typename C, typename Out>
std::vector<Out> Drain(dds_entity_t reader, StateChanges state_changes) {
  const bool keep = state_changes == StateChanges::kKeep;
  std::vector<Out> out;
  constexpr size_t kMax = 64;
  for (;;) {
    void* samples[kMax] = {nullptr};
    dds_sample_info_t infos[kMax];
    const dds_return_t n = dds_take(reader, samples, infos, kMax, kMax);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i)
      if (keep || infos[i].valid_data) out.push_back(FromIdl(*static_cast<const C*>(samples[i]), infos[i]));
    dds_return_loan(reader, samples, n);
    if (n < static_cast<dds_return_t>(kMax)) break;
  }
  return out;
}

}  // namespace

void Write(dds_entity_t writer, const RunDefinitionMsg& msg) {
  const cgnp_RunDefinition s = ToIdl(msg);
  CheckWrite(dds_write(writer, &s));
}

void Write(dds_entity_t writer, const TaskBatchMsg& msg) {
  const IdlTaskBatch s(msg);
  CheckWrite(dds_write(writer, &s.sample()));
}

void Write(dds_entity_t writer, const ResultBatchMsg& msg) {
  const IdlResultBatch s(msg);
  CheckWrite(dds_write(writer, &s.sample()));
}

void Write(dds_entity_t writer, const WorkerStatusMsg& msg) {
  const cgnp_WorkerStatus s = ToIdl(msg);
  CheckWrite(dds_write(writer, &s));
}

void Write(dds_entity_t writer, const Progress& progress) {
  const cgnp_Progress s = ToIdl(progress);
  CheckWrite(dds_write(writer, &s));
}

void Write(dds_entity_t writer, const GenerationMsg& msg) {
  const cgnp_GenerationStats s = ToIdl(msg);
  CheckWrite(dds_write(writer, &s));
}

void Dispose(dds_entity_t writer, const WorkerStatusMsg& msg) {
  const cgnp_WorkerStatus s = ToIdl(msg);
  CheckWrite(dds_writedispose(writer, &s));
}

void Dispose(dds_entity_t writer, const RunDefinitionMsg& msg) {
  // Only the key counts; the rest as it is in `msg`.
  const cgnp_RunDefinition s = ToIdl(msg);
  CheckWrite(dds_dispose(writer, &s));
}

std::vector<RunDefinitionMsg> TakeRunDefinitions(dds_entity_t reader) {
  return Drain<cgnp_RunDefinition, RunDefinitionMsg>(reader, StateChanges::kKeep);
}

std::vector<TaskBatchMsg> TakeTaskBatches(dds_entity_t reader) {
  return Drain<cgnp_TaskBatch, TaskBatchMsg>(reader, StateChanges::kDrop);
}

std::vector<ResultBatchMsg> TakeResultBatches(dds_entity_t reader) {
  return Drain<cgnp_ResultBatch, ResultBatchMsg>(reader, StateChanges::kDrop);
}

std::vector<WorkerStatusMsg> TakeWorkerStatus(dds_entity_t reader) {
  return Drain<cgnp_WorkerStatus, WorkerStatusMsg>(reader, StateChanges::kKeep);
}

std::vector<Progress> TakeProgress(dds_entity_t reader) {
  return Drain<cgnp_Progress, Progress>(reader, StateChanges::kKeep);
}

std::vector<GenerationMsg> TakeGenerations(dds_entity_t reader) {
  return Drain<cgnp_GenerationStats, GenerationMsg>(reader, StateChanges::kDrop);
}

}  // namespace cgnp::dds
