#include "dds/writer_identity.h"

#include <cstdio>

namespace cgnp::dds {

std::string GuidText(const dds_guid_t& guid) {
  return std::string(reinterpret_cast<const char*>(guid.v), sizeof guid.v);
}

std::string GuidHex(const std::string& guid) {
  std::string out;
  char digits[3];
  for (size_t i = 0; i < guid.size() && i < 8; ++i) {
    std::snprintf(digits, sizeof digits, "%02x", static_cast<unsigned char>(guid[i]));
    out += digits;
  }
  return out;
}

std::string ParticipantGuid(dds_entity_t participant) {
  dds_guid_t guid;
  if (dds_get_guid(participant, &guid) != DDS_RETCODE_OK) return "";
  return GuidText(guid);
}

std::string WriterParticipant(dds_entity_t reader, dds_instance_handle_t publication) {
  if (publication == 0) return "";
  dds_builtintopic_endpoint_t* endpoint = dds_get_matched_publication_data(reader, publication);
  if (!endpoint) return "";
  const std::string key = GuidText(endpoint->participant_key);
  dds_builtintopic_free_endpoint(endpoint);
  return key;
}

bool WriterMatched(dds_entity_t reader, dds_instance_handle_t publication) {
  return !WriterParticipant(reader, publication).empty();
}

}  // namespace cgnp::dds
