#ifndef CGNP_DDS_TOPICS_H_
#define CGNP_DDS_TOPICS_H_

#include <string>

#include "dds/entity.h"

namespace cgnp::dds {

// The trainer's topics (idl/cgnp.idl); names and QoS are documented in idl/README.md.
enum class TopicKind { kRunDefinition, kTasks, kResults, kWorkerStatus, kProgress, kGeneration };

// The instances (generations and hill-climbing rounds) a cgnp_generation writer or reader
// holds at most: what the largest run a config allows has (ga.generations and
// hill_climbing.max_rounds are at most 100000 each, plus generation 0), so that the
// coordinator's writer never reaches it, while a reader's memory stays bounded whatever
// others on the domain write.
inline constexpr int kMaxGenerationInstances = 200001;

const char* TopicName(TopicKind kind);

// A participant on `domain` (the DDS config was chosen by SelectDdsConfig before). When
// Cyclone refuses a config given by --dds-config, throws InputError naming that file.
Entity CreateParticipant(int domain);

// The topic, and readers and writers with the topic's QoS, in the default partition or in
// `partition`.
Entity CreateTopic(dds_entity_t participant, TopicKind kind);
// `max_samples` > 0 bounds the samples the reader holds before they are taken (resource
// limits): a reliable writer's samples beyond it wait with their writer and are sent again
// later, so a flood cannot make the reader grow (dds/sample_limits.h).
Entity CreateReader(dds_entity_t participant, dds_entity_t topic, TopicKind kind, const std::string& partition = "",
                    int max_samples = 0);
Entity CreateWriter(dds_entity_t participant, dds_entity_t topic, TopicKind kind, const std::string& partition = "");
// A reader of a state topic that keeps the last `depth` samples of each instance rather than
// one: several writers may write one key (a record forged under a real run's id), and each
// one's sample must survive until it is taken. `max_samples` as for CreateReader.
Entity CreateDeepReader(dds_entity_t participant, dds_entity_t topic, TopicKind kind, int depth, int max_samples = 0);

// The partition of worker `worker_id`'s tasks: the coordinator writes each worker's tasks
// there, so that a batch travels to its worker only, not to every worker on the domain.
std::string TaskPartition(const std::string& worker_id);

// Whether `worker_id` may name a worker: not empty, and none of the partition wildcards
// * ? [ ] \ (which would let it read other workers' tasks).
bool ValidWorkerId(const std::string& worker_id);

}  // namespace cgnp::dds

#endif  // CGNP_DDS_TOPICS_H_
