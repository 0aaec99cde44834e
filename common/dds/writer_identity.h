#ifndef CGNP_DDS_WRITER_IDENTITY_H_
#define CGNP_DDS_WRITER_IDENTITY_H_

#include <string>

#include <dds/dds.h>

namespace cgnp::dds {

// Who wrote a sample. Plain DDS authenticates nobody, but every sample carries the
// publication handle of its writer, and a reader knows the participant behind each writer
// it matched: the coordinator and the workers bind a worker id or a run to the participant
// that first spoke for it (README "What the service trusts").

// The participant GUID (16 bytes) of `guid`'s owner, as a string usable as a key.
std::string GuidText(const dds_guid_t& guid);
// The first 8 bytes of a GUID as 16 hex digits: enough to tell participants apart in a log.
std::string GuidHex(const std::string& guid);
// This process's participant GUID.
std::string ParticipantGuid(dds_entity_t participant);

// The participant GUID of the writer behind `publication`, as `reader` matched it; "" when
// that writer is not (or no longer) matched: it left, or its participant's lease ran out.
std::string WriterParticipant(dds_entity_t reader, dds_instance_handle_t publication);
// Whether `reader` still matches the writer behind `publication`.
bool WriterMatched(dds_entity_t reader, dds_instance_handle_t publication);

}  // namespace cgnp::dds

#endif  // CGNP_DDS_WRITER_IDENTITY_H_
