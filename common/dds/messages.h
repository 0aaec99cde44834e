#ifndef CGNP_DDS_MESSAGES_H_
#define CGNP_DDS_MESSAGES_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <dds/dds.h>

#include "dds/progress.h"

namespace cgnp::dds {

// C++ forms of the IDL's samples (idl/cgnp.idl), with Write and Take for each (the
// conversion to and from the generated C structs: message_conversion.h); a run's progress
// is the Progress record (progress.h). Take returns every sample available and
// removes it from the reader; `alive` is false for a keyed instance whose writer disposed it
// or is gone (the sample then only carries the key).

struct RunDefinitionMsg {
  std::string run_id = {};
  std::uint64_t content_hash = 0;
  std::string build_fingerprint = {};
  int protocol_version = 0;
  std::string definition = {};   // pb::RunDefinition, binary
  bool alive = true;
  dds_instance_handle_t publication_handle = 0;   // of the writer that sent it (sample info)

  bool operator==(const RunDefinitionMsg&) const = default;
};

struct TaskMsg {
  std::uint64_t task_id = 0;
  std::vector<double> genome = {};
  std::int32_t block_begin = 0, block_end = 0;   // a shot slice; block_end 0: the whole evaluation

  bool operator==(const TaskMsg&) const = default;
};

struct TaskBatchMsg {
  std::string worker_id = {};
  std::string run_id = {};
  std::uint64_t content_hash = 0;
  std::vector<TaskMsg> tasks = {};
  dds_instance_handle_t publication_handle = 0;   // of the writer that sent it (sample info)

  bool operator==(const TaskBatchMsg&) const = default;
};

struct ResultMsg {
  std::uint64_t task_id = 0;
  bool ok = false;
  double fitness = 0;
  std::string error = {};
  double seconds = 0;
  std::vector<std::pair<std::string, double>> metrics = {};
  std::vector<double> block_records = {};   // a shot slice's answer

  bool operator==(const ResultMsg&) const = default;
};

struct ResultBatchMsg {
  std::string run_id = {};
  std::string worker_id = {};
  std::vector<ResultMsg> results = {};
  dds_instance_handle_t publication_handle = 0;   // of the writer that sent it (sample info)

  bool operator==(const ResultBatchMsg&) const = default;
};

// A worker's capacity (WorkerStatusMsg::capacity: tasks per run it takes at once) when none
// is set: this many per evaluation thread. The worker service advertises it; the dispatch
// benchmark reports it.
inline constexpr int kTaskCapacityPerThread = 32;
// `capacity` when set (> 0), else kTaskCapacityPerThread x `threads`.
inline int TaskCapacity(int capacity, int threads) {
  return capacity > 0 ? capacity : kTaskCapacityPerThread * threads;
}

struct WorkerStatusMsg {
  std::string worker_id = {};
  std::string host = {};
  int pid = 0;
  int threads = 0;
  int capacity = 0;
  int in_hand = 0;
  std::uint64_t tasks_done = 0;
  std::string build_fingerprint = {};
  int protocol_version = 0;
  bool alive = true;
  dds_instance_handle_t publication_handle = 0;   // of the writer that sent it (sample info)
  std::uint64_t samples_dropped = 0;   // stray or hostile samples it dropped so far
  std::string drops = {};              // those by reason, "kind N, kind N"

  bool operator==(const WorkerStatusMsg&) const = default;
};

// One generation or hill-climbing round of a run (cgnp_generation), for curves: what the
// run's generations.csv row says, as the coordinator publishes it at each row.
struct GenerationMsg {
  std::string run_id = {};
  int generation = 0;            // GA generation, or G + hill-climbing round
  std::string phase = {};        // ga, hill_climbing
  double best = 0;
  double mean = 0;
  double min = 0;
  std::uint64_t evaluations = 0;
  bool alive = true;
  dds_instance_handle_t publication_handle = 0;   // of the writer that sent it (sample info)

  bool operator==(const GenerationMsg&) const = default;
};

// Each Write throws std::runtime_error when Cyclone refuses the sample.
void Write(dds_entity_t writer, const RunDefinitionMsg& msg);
void Write(dds_entity_t writer, const TaskBatchMsg& msg);
void Write(dds_entity_t writer, const ResultBatchMsg& msg);
void Write(dds_entity_t writer, const WorkerStatusMsg& msg);
void Write(dds_entity_t writer, const Progress& progress);
void Write(dds_entity_t writer, const GenerationMsg& msg);

// Disposes the keyed instance named by the message's key.
void Dispose(dds_entity_t writer, const WorkerStatusMsg& msg);
void Dispose(dds_entity_t writer, const RunDefinitionMsg& msg);

std::vector<RunDefinitionMsg> TakeRunDefinitions(dds_entity_t reader);
std::vector<TaskBatchMsg> TakeTaskBatches(dds_entity_t reader);
std::vector<ResultBatchMsg> TakeResultBatches(dds_entity_t reader);
std::vector<WorkerStatusMsg> TakeWorkerStatus(dds_entity_t reader);
std::vector<Progress> TakeProgress(dds_entity_t reader);
// Samples with data only: a generation's instance going away says nothing a curve needs.
std::vector<GenerationMsg> TakeGenerations(dds_entity_t reader);

}  // namespace cgnp::dds

#endif  // CGNP_DDS_MESSAGES_H_
