#include "dds/message_conversion.h"

#include <string>

namespace cgnp::dds {
namespace {

char* Str(const std::string& s) { return const_cast<char*>(s.c_str()); }
// Key-only samples may come without their other strings.
std::string Text(const char* s) { return s ? s : ""; }

template <typename Seq, typename T>
Seq Borrow(const std::vector<T>& v) {
  return Seq{._maximum = static_cast<uint32_t>(v.size()),
             ._length = static_cast<uint32_t>(v.size()),
             ._buffer = const_cast<T*>(v.data()),
             ._release = false};
}

template <typename T>
std::vector<T> Vector(const T* buffer, uint32_t length) {
  return std::vector<T>(buffer, buffer + length);
}

bool Alive(const dds_sample_info_t& info) { return info.instance_state == DDS_IST_ALIVE; }

}  // namespace

cgnp_RunDefinition ToIdl(const RunDefinitionMsg& msg) {
  const auto size = static_cast<uint32_t>(msg.definition.size());
  return cgnp_RunDefinition{
      .run_id = Str(msg.run_id),
      .content_hash = msg.content_hash,
      .build_fingerprint = Str(msg.build_fingerprint),
      .protocol_version = msg.protocol_version,
      .definition = {._maximum = size,
                     ._length = size,
                     ._buffer = reinterpret_cast<uint8_t*>(const_cast<char*>(msg.definition.data())),
                     ._release = false}};
}

cgnp_WorkerStatus ToIdl(const WorkerStatusMsg& m) {
  return cgnp_WorkerStatus{.worker_id = Str(m.worker_id),
                           .host = Str(m.host),
                           .pid = m.pid,
                           .threads = m.threads,
                           .capacity = m.capacity,
                           .in_hand = m.in_hand,
                           .tasks_done = m.tasks_done,
                           .build_fingerprint = Str(m.build_fingerprint),
                           .protocol_version = m.protocol_version,
                           .samples_dropped = m.samples_dropped,
                           .drops = Str(m.drops)};
}

cgnp_Progress ToIdl(const Progress& m) {
  return cgnp_Progress{.run_id = Str(m.run_id),
                       .name = Str(m.name),
                       .phase = Str(m.phase),
                       .generation = m.generation,
                       .generations = m.generations,
                       .best = m.best,
                       .mean = m.mean,
                       .evaluations_done = m.evaluations_done,
                       .evaluations_total = m.evaluations_total,
                       .workers_alive = m.workers_alive,
                       .elapsed_s = m.elapsed_s,
                       .eta_s = m.eta_s,
                       .message = Str(m.message),
                       .samples_dropped = m.samples_dropped,
                       .worker_samples_dropped = m.worker_samples_dropped};
}

cgnp_GenerationStats ToIdl(const GenerationMsg& m) {
  return cgnp_GenerationStats{.run_id = Str(m.run_id),
                              .generation = m.generation,
                              .phase = Str(m.phase),
                              .best = m.best,
                              .mean = m.mean,
                              .min = m.min,
                              .evaluations = m.evaluations};
}

IdlTaskBatch::IdlTaskBatch(const TaskBatchMsg& msg) : tasks_(msg.tasks.size()) {
  for (size_t i = 0; i < tasks_.size(); ++i)
    tasks_[i] = cgnp_Task{.task_id = msg.tasks[i].task_id,
                          .genome = Borrow<dds_sequence_double>(msg.tasks[i].genome),
                          .block_begin = msg.tasks[i].block_begin,
                          .block_end = msg.tasks[i].block_end};
  sample_ = cgnp_TaskBatch{.worker_id = Str(msg.worker_id),
                           .run_id = Str(msg.run_id),
                           .content_hash = msg.content_hash,
                           .tasks = Borrow<dds_sequence_cgnp_Task>(tasks_)};
}

IdlResultBatch::IdlResultBatch(const ResultBatchMsg& msg)
    : metrics_(msg.results.size()), results_(msg.results.size()) {
  for (size_t i = 0; i < results_.size(); ++i) {
    const ResultMsg& r = msg.results[i];
    for (const auto& [name, value] : r.metrics) metrics_[i].push_back(cgnp_Metric{.name = Str(name), .value = value});
    results_[i] = cgnp_Result{.task_id = r.task_id,
                              .ok = r.ok,
                              .fitness = r.fitness,
                              .error = Str(r.error),
                              .seconds = r.seconds,
                              .metrics = Borrow<dds_sequence_cgnp_Metric>(metrics_[i]),
                              .block_records = Borrow<dds_sequence_double>(r.block_records)};
  }
  sample_ = cgnp_ResultBatch{.run_id = Str(msg.run_id),
                             .worker_id = Str(msg.worker_id),
                             .results = Borrow<dds_sequence_cgnp_Result>(results_)};
}

RunDefinitionMsg FromIdl(const cgnp_RunDefinition& s, const dds_sample_info_t& info) {
  RunDefinitionMsg m;
  m.run_id = Text(s.run_id);
  m.alive = Alive(info);
  m.publication_handle = info.publication_handle;
  if (info.valid_data) {
    m.content_hash = s.content_hash;
    m.build_fingerprint = Text(s.build_fingerprint);
    m.protocol_version = s.protocol_version;
    m.definition.assign(reinterpret_cast<const char*>(s.definition._buffer), s.definition._length);
  }
  return m;
}

TaskBatchMsg FromIdl(const cgnp_TaskBatch& s, const dds_sample_info_t& info) {
  TaskBatchMsg m{Text(s.worker_id), Text(s.run_id), s.content_hash, {}, info.publication_handle};
  for (uint32_t i = 0; i < s.tasks._length; ++i) {
    const cgnp_Task& t = s.tasks._buffer[i];
    m.tasks.push_back(TaskMsg{t.task_id, Vector(t.genome._buffer, t.genome._length), t.block_begin, t.block_end});
  }
  return m;
}

ResultBatchMsg FromIdl(const cgnp_ResultBatch& s, const dds_sample_info_t& info) {
  ResultBatchMsg m{Text(s.run_id), Text(s.worker_id), {}, info.publication_handle};
  for (uint32_t i = 0; i < s.results._length; ++i) {
    const cgnp_Result& r = s.results._buffer[i];
    ResultMsg result{r.task_id, r.ok, r.fitness, Text(r.error), r.seconds, {},
                     Vector(r.block_records._buffer, r.block_records._length)};
    for (uint32_t k = 0; k < r.metrics._length; ++k)
      result.metrics.emplace_back(Text(r.metrics._buffer[k].name), r.metrics._buffer[k].value);
    m.results.push_back(std::move(result));
  }
  return m;
}

WorkerStatusMsg FromIdl(const cgnp_WorkerStatus& s, const dds_sample_info_t& info) {
  WorkerStatusMsg m;
  m.worker_id = Text(s.worker_id);
  m.alive = Alive(info);
  m.publication_handle = info.publication_handle;
  if (info.valid_data) {
    m.host = Text(s.host);
    m.pid = s.pid;
    m.threads = s.threads;
    m.capacity = s.capacity;
    m.in_hand = s.in_hand;
    m.tasks_done = s.tasks_done;
    m.build_fingerprint = Text(s.build_fingerprint);
    m.protocol_version = s.protocol_version;
    m.samples_dropped = s.samples_dropped;
    m.drops = Text(s.drops);
  }
  return m;
}

Progress FromIdl(const cgnp_Progress& s, const dds_sample_info_t& info) {
  Progress m;
  m.run_id = Text(s.run_id);
  m.alive = Alive(info);
  m.publication_handle = info.publication_handle;
  if (info.valid_data) {
    m.name = Text(s.name);
    m.phase = Text(s.phase);
    m.generation = s.generation;
    m.generations = s.generations;
    m.best = s.best;
    m.mean = s.mean;
    m.evaluations_done = s.evaluations_done;
    m.evaluations_total = s.evaluations_total;
    m.workers_alive = s.workers_alive;
    m.elapsed_s = s.elapsed_s;
    m.eta_s = s.eta_s;
    m.message = Text(s.message);
    m.samples_dropped = s.samples_dropped;
    m.worker_samples_dropped = s.worker_samples_dropped;
  }
  return m;
}

GenerationMsg FromIdl(const cgnp_GenerationStats& s, const dds_sample_info_t& info) {
  GenerationMsg m;
  m.run_id = Text(s.run_id);
  m.generation = s.generation;
  m.alive = Alive(info);
  m.publication_handle = info.publication_handle;
  if (info.valid_data) {
    m.phase = Text(s.phase);
    m.best = s.best;
    m.mean = s.mean;
    m.min = s.min;
    m.evaluations = s.evaluations;
  }
  return m;
}

}  // namespace cgnp::dds
