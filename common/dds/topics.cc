#include "dds/topics.h"

#include <algorithm>
#include <memory>

#include "cgnp.h"
#include "dds/dds_config.h"
#include "util/input_error.h"

namespace cgnp::dds {
namespace {

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using Qos = std::unique_ptr<dds_qos_t, QosDeleter>;

const dds_topic_descriptor_t* Descriptor(TopicKind kind) {
  switch (kind) {
    case TopicKind::kRunDefinition: return &cgnp_RunDefinition_desc;
    case TopicKind::kTasks: return &cgnp_TaskBatch_desc;
    case TopicKind::kResults: return &cgnp_ResultBatch_desc;
    case TopicKind::kWorkerStatus: return &cgnp_WorkerStatus_desc;
    case TopicKind::kProgress: return &cgnp_Progress_desc;
    case TopicKind::kGeneration: return &cgnp_GenerationStats_desc;
  }
  return nullptr;
}

// The QoS of each topic (idl/README.md says why).
Qos QosFor(TopicKind kind) {
  Qos qos(dds_create_qos());
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  switch (kind) {
    case TopicKind::kRunDefinition:
    case TopicKind::kWorkerStatus:
    case TopicKind::kProgress:
      // State: the latest sample per key, kept for readers that join later.
      dds_qset_durability(qos.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 1);
      break;
    case TopicKind::kGeneration:
      // History: one instance per generation, each kept for readers that join later, so
      // that they get the whole curve; bounded (topics.h).
      dds_qset_durability(qos.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_resource_limits(qos.get(), kMaxGenerationInstances, kMaxGenerationInstances, 1);
      break;
    case TopicKind::kTasks:
    case TopicKind::kResults:
      // Work: every sample matters and none may be overwritten; the coordinator's flow
      // control bounds how many are outstanding, so keep-all cannot grow without bound.
      dds_qset_durability(qos.get(), DDS_DURABILITY_VOLATILE);
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_ALL, 0);
      break;
  }
  dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
  return qos;
}

// Bounds the samples of a reader: in all, and per instance (at least `depth`, which the
// history keeps of each). The bounds the topic's QoS has (cgnp_generation's) stay, the
// samples per instance raised to `depth`.
void LimitSamples(dds_qos_t* qos, int max_samples, int depth) {
  int32_t samples = DDS_LENGTH_UNLIMITED, instances = DDS_LENGTH_UNLIMITED, per_instance = DDS_LENGTH_UNLIMITED;
  dds_qget_resource_limits(qos, &samples, &instances, &per_instance);
  if (max_samples > 0) {
    samples = max_samples;
    per_instance = depth > 0 ? std::min(depth, max_samples) : max_samples;
  } else if (depth > 0 && per_instance != DDS_LENGTH_UNLIMITED) {
    per_instance = depth;
  } else {
    return;
  }
  dds_qset_resource_limits(qos, samples, instances, per_instance);
}

}  // namespace

const char* TopicName(TopicKind kind) {
  switch (kind) {
    case TopicKind::kRunDefinition: return "cgnp_run_definition";
    case TopicKind::kTasks: return "cgnp_tasks";
    case TopicKind::kResults: return "cgnp_results";
    case TopicKind::kWorkerStatus: return "cgnp_worker_status";
    case TopicKind::kProgress: return "cgnp_progress";
    case TopicKind::kGeneration: return "cgnp_generation";
  }
  return "?";
}

Entity CreateParticipant(int domain) {
  const dds_entity_t participant = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
  if (participant < 0 && !DdsConfigFromFlag().empty())
    throw InputError(DdsConfigFromFlag() + ": --dds-config: Cyclone DDS cannot create a participant with this config (" +
                     dds_strretcode(participant) + ")");
  return Entity(Check(participant, "creating the DDS participant"));
}

Entity CreateTopic(dds_entity_t participant, TopicKind kind) {
  const Qos qos = QosFor(kind);
  return Entity(Check(dds_create_topic(participant, Descriptor(kind), TopicName(kind), qos.get(), nullptr),
                      TopicName(kind)));
}

Entity CreateReader(dds_entity_t participant, dds_entity_t topic, TopicKind kind, const std::string& partition,
                    int max_samples) {
  const Qos qos = QosFor(kind);
  if (!partition.empty()) dds_qset_partition1(qos.get(), partition.c_str());
  LimitSamples(qos.get(), max_samples, kind == TopicKind::kTasks || kind == TopicKind::kResults ? 0 : 1);
  return Entity(Check(dds_create_reader(participant, topic, qos.get(), nullptr), "creating a reader"));
}

Entity CreateDeepReader(dds_entity_t participant, dds_entity_t topic, TopicKind kind, int depth, int max_samples) {
  const Qos qos = QosFor(kind);
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, depth);
  LimitSamples(qos.get(), max_samples, depth);
  return Entity(Check(dds_create_reader(participant, topic, qos.get(), nullptr), "creating a reader"));
}

Entity CreateWriter(dds_entity_t participant, dds_entity_t topic, TopicKind kind, const std::string& partition) {
  const Qos qos = QosFor(kind);
  if (!partition.empty()) dds_qset_partition1(qos.get(), partition.c_str());
  return Entity(Check(dds_create_writer(participant, topic, qos.get(), nullptr), "creating a writer"));
}

std::string TaskPartition(const std::string& worker_id) { return "cgnp.tasks." + worker_id; }

bool ValidWorkerId(const std::string& worker_id) {
  return !worker_id.empty() && worker_id.find_first_of("*?[]\\") == std::string::npos;
}

}  // namespace cgnp::dds
