#ifndef CGNP_WORKER_SCENARIOS_SCENARIO_CONFIG_H_
#define CGNP_WORKER_SCENARIOS_SCENARIO_CONFIG_H_

#include <string>

#include "proto/scenario.pb.h"
#include "sim/platform.h"

namespace cgnp {

// Reads a scenario file (protobuf text format) and resolves it. Throws InputError naming
// the file and the place.
pb::Scenario LoadScenario(const std::string& path);

// Parses scenario text (not yet resolved).
pb::Scenario ParseScenarioText(const std::string& text, const std::string& file);

// Fills every unset field with its default (resolver.h: 0, or unset for an `optional`
// field) and checks every value's range; throws InputError ("file: goal_defending.shots:
// ...") for a value out of range or no scenario.
// Resolving a resolved scenario changes nothing.
pb::Scenario ResolveScenario(const pb::Scenario& scenario, const std::string& file);

sim::PlatformSettings PlatformOf(const pb::Scenario& resolved);

}  // namespace cgnp

#endif  // CGNP_WORKER_SCENARIOS_SCENARIO_CONFIG_H_
