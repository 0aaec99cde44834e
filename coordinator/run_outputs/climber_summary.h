#ifndef CGNP_COORDINATOR_RUN_OUTPUTS_CLIMBER_SUMMARY_H_
#define CGNP_COORDINATOR_RUN_OUTPUTS_CLIMBER_SUMMARY_H_

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

namespace cgnp {

// One hill climber's account in summary.json ("hc_climbers", issue 15 "Where evaluations
// go"): where it started, where it ended and what it cost. Climbers are listed in the order
// they were chosen, the best distinct genome of the final GA population first.
struct ClimberSummary {
  int start_rank = 0;             // 1: the best distinct genome of the final GA population
  double start_fitness = 0;
  double end_fitness = 0;
  int end_rank = 0;               // among the climbers at the end, 1: the best (ties: the earlier)
  std::uint64_t evaluations = 0;  // hill climbing's, a neighbour two climbers share counted for the first
  int rounds_moved = 0;           // rounds in which it moved to a strictly better neighbour
  bool improved() const { return end_fitness > start_fitness; }
};

// The accounts of climbers that started at `start_fitness` (best first) and ended at
// `end_fitness`, with each one's evaluations and moves; empty unless the four agree in size
// (a checkpoint of a version that did not keep the moves).
std::vector<ClimberSummary> SummariseClimbers(const std::vector<double>& start_fitness,
                                              const std::vector<double>& end_fitness,
                                              const std::vector<std::uint64_t>& evaluations,
                                              const std::vector<int>& rounds_moved);

// The hill-climbing evaluations spent on climbers that never improved.
std::uint64_t EvaluationsOnClimbersThatNeverImproved(const std::vector<ClimberSummary>& climbers);

// To and from summary.json's objects ({"start_rank": 1, ..., "improved": true}).
nlohmann::json ClimbersToJson(const std::vector<ClimberSummary>& climbers);
// Throws InputError naming `where` for an entry that is not such an object.
std::vector<ClimberSummary> ClimbersFromJson(const nlohmann::json& j, const std::string& where);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_RUN_OUTPUTS_CLIMBER_SUMMARY_H_
