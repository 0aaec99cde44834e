#ifndef CGNP_TESTS_SUPPORT_NORMALISED_OUTPUTS_H_
#define CGNP_TESTS_SUPPORT_NORMALISED_OUTPUTS_H_

// What two runs of one config and seed must agree in, whoever evaluated them: their output
// files without the fields that measure time or the machine. One definition for the
// integration harness and the golden-outputs test.
#include <string>

#include <nlohmann/json.hpp>

namespace cgnp::testing {

// generations.csv without its last column, `seconds`.
std::string GenerationsWithoutSeconds(const std::string& csv);

// summary.json without wall_seconds, workers_seen and dispatch.
nlohmann::json SummaryWithoutTimings(nlohmann::json summary);

}  // namespace cgnp::testing

#endif  // CGNP_TESTS_SUPPORT_NORMALISED_OUTPUTS_H_
