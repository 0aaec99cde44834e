#include "progress_reader.h"

#include "dds/messages.h"
#include "dds/topics.h"

namespace cgnp {

ProgressReader::ProgressReader(int domain)
    : participant_(dds::CreateParticipant(domain)),
      topic_(dds::CreateTopic(participant_.get(), dds::TopicKind::kProgress)),
      reader_(dds::CreateReader(participant_.get(), topic_.get(), dds::TopicKind::kProgress)) {}

std::vector<dds::Progress> ProgressReader::Take() { return dds::TakeProgress(reader_.get()); }

}  // namespace cgnp
