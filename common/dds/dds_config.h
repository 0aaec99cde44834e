#ifndef CGNP_DDS_DDS_CONFIG_H_
#define CGNP_DDS_DDS_CONFIG_H_

#include <cstddef>
#include <string>

namespace cgnp::dds {

// Chooses the Cyclone DDS configuration every participant of this process uses, and sets
// CYCLONEDDS_URI to it before any participant exists:
//   1. `flag_path` (--dds-config), when given;
//   2. else CYCLONEDDS_URI, when set;
//   3. else the project's loopback-only config (configs/dds/loopback.xml), found relative to
//      the executable (build/bin/../../configs/dds, ../share/cgnp/dds, /usr/share/cgnp/dds)
//      or through CGNP_CONFIG_DIR.
// Never falls back to Cyclone's built-in default, which multicasts on every interface:
// throws InputError when no config can be found. Returns a line for the log saying which
// config is in use. A `flag_path` is checked first (CheckDdsConfigFile).
std::string SelectDdsConfig(const std::string& flag_path);

// Checks a --dds-config file up front, as every input is checked: a regular file of at most
// 1 MiB (util/input_file.h), UTF-8, well-formed XML whose root element is <CycloneDDS>.
// Throws InputError "PATH: --dds-config: what" (with LINE:COLUMN for XML errors). What
// Cyclone itself refuses in a well-formed file surfaces when the participant is created
// (CreateParticipant, dds/topics.h), as an InputError naming the file too.
void CheckDdsConfigFile(const std::string& path);

// Makes every participant this process creates from now on drop samples whose serialised
// size exceeds `bytes`, in either direction (Cyclone's Internal/MaxSampleSize): appends the
// setting to CYCLONEDDS_URI as an XML fragment, after whatever config was selected, so it
// holds under any config (later sources win in Cyclone's merge). A larger sample is dropped
// when its first fragment arrives, with a Cyclone warning, before any of it is stored.
// Call after SelectDdsConfig and before the first participant (the domain takes its config
// then). Returns a line for the log.
std::string LimitSampleSize(std::size_t bytes);

// The file SelectDdsConfig took from --dds-config, absolute; empty when the config came
// from elsewhere (CYCLONEDDS_URI, the loopback default) or none was selected yet.
std::string DdsConfigFromFlag();

}  // namespace cgnp::dds

#endif  // CGNP_DDS_DDS_CONFIG_H_
