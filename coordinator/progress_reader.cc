#include "progress_reader.h"

#include "dds/messages.h"
#include "dds/topics.h"
#include "dds/writer_identity.h"

namespace cgnp {

ProgressReader::ProgressReader(int domain)
    : participant_(dds::CreateParticipant(domain)),
      topic_(dds::CreateTopic(participant_.get(), dds::TopicKind::kProgress)),
      reader_(dds::CreateDeepReader(participant_.get(), topic_.get(), dds::TopicKind::kProgress, 16)) {}

std::vector<dds::Progress> ProgressReader::Take() { return dds::TakeProgress(reader_.get()); }

std::string ProgressReader::WriterOf(const dds::Progress& record) const { return dds::GuidHex(ParticipantOf(record)); }

std::string ProgressReader::ParticipantOf(const dds::Progress& record) const {
  return dds::WriterParticipant(reader_.get(), record.publication_handle);
}

}  // namespace cgnp
