#ifndef CGNP_DDS_TOPICS_H_
#define CGNP_DDS_TOPICS_H_

#include "dds/entity.h"

namespace cgnp::dds {

// The trainer's topics (idl/cgnp.idl); names and QoS are documented in idl/README.md.
enum class TopicKind { kRunDefinition, kTasks, kResults, kWorkerStatus, kProgress };

const char* TopicName(TopicKind kind);

// A participant on `domain` (the DDS config was chosen by SelectDdsConfig before).
Entity CreateParticipant(int domain);

// The topic, and readers and writers with the topic's QoS.
Entity CreateTopic(dds_entity_t participant, TopicKind kind);
Entity CreateReader(dds_entity_t participant, dds_entity_t topic, TopicKind kind);
Entity CreateWriter(dds_entity_t participant, dds_entity_t topic, TopicKind kind);

}  // namespace cgnp::dds

#endif  // CGNP_DDS_TOPICS_H_
