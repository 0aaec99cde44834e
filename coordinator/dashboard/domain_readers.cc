#include "dashboard/domain_readers.h"

#include "dds/topics.h"
#include "dds/writer_identity.h"

namespace cgnp {

DomainReaders::DomainReaders(dds_entity_t participant)
    : generation_topic_(dds::CreateTopic(participant, dds::TopicKind::kGeneration)),
      generation_reader_(dds::CreateDeepReader(participant, generation_topic_.get(), dds::TopicKind::kGeneration, 16)),
      status_topic_(dds::CreateTopic(participant, dds::TopicKind::kWorkerStatus)),
      status_reader_(dds::CreateReader(participant, status_topic_.get(), dds::TopicKind::kWorkerStatus, "", 1024)) {}

std::vector<dds::GenerationMsg> DomainReaders::TakeGenerations() {
  return dds::TakeGenerations(generation_reader_.get());
}

std::string DomainReaders::GenerationParticipant(const dds::GenerationMsg& sample) {
  if (const auto it = generation_writers_.find(sample.publication_handle); it != generation_writers_.end())
    return it->second;
  const std::string participant = dds::WriterParticipant(generation_reader_.get(), sample.publication_handle);
  if (participant.empty()) return participant;   // gone: nothing to keep
  if (generation_writers_.size() >= kMaxWritersCached) generation_writers_.clear();
  return generation_writers_.emplace(sample.publication_handle, participant).first->second;
}

std::vector<dds::WorkerStatusMsg> DomainReaders::TakeStatuses() { return dds::TakeWorkerStatus(status_reader_.get()); }

std::string DomainReaders::StatusParticipant(const dds::WorkerStatusMsg& status) const {
  return dds::WriterParticipant(status_reader_.get(), status.publication_handle);
}

bool DomainReaders::StatusWriterAlive(dds_instance_handle_t publication) const {
  return dds::WriterMatched(status_reader_.get(), publication);
}

}  // namespace cgnp
