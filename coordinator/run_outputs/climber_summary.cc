#include "run_outputs/climber_summary.h"

#include <numeric>

#include "util/input_error.h"

namespace cgnp {

std::vector<ClimberSummary> SummariseClimbers(const std::vector<double>& start_fitness,
                                              const std::vector<double>& end_fitness,
                                              const std::vector<std::uint64_t>& evaluations,
                                              const std::vector<int>& rounds_moved) {
  const size_t n = start_fitness.size();
  if (end_fitness.size() != n || evaluations.size() != n || rounds_moved.size() != n) return {};
  std::vector<ClimberSummary> out(n);
  for (size_t c = 0; c < n; ++c) {
    out[c].start_rank = static_cast<int>(c) + 1;
    out[c].start_fitness = start_fitness[c];
    out[c].end_fitness = end_fitness[c];
    out[c].evaluations = evaluations[c];
    out[c].rounds_moved = rounds_moved[c];
    // Rank at the end: 1 + the climbers ahead of it (better, or as good and chosen earlier).
    int ahead = 0;
    for (size_t o = 0; o < n; ++o)
      if (end_fitness[o] > end_fitness[c] || (end_fitness[o] == end_fitness[c] && o < c)) ++ahead;
    out[c].end_rank = ahead + 1;
  }
  return out;
}

std::uint64_t EvaluationsOnClimbersThatNeverImproved(const std::vector<ClimberSummary>& climbers) {
  return std::accumulate(climbers.begin(), climbers.end(), std::uint64_t{0},
                         [](std::uint64_t sum, const ClimberSummary& c) { return sum + (c.improved() ? 0 : c.evaluations); });
}

nlohmann::json ClimbersToJson(const std::vector<ClimberSummary>& climbers) {
  nlohmann::json out = nlohmann::json::array();
  for (const ClimberSummary& c : climbers)
    out.push_back({{"start_rank", c.start_rank},
                   {"start_fitness", c.start_fitness},
                   {"end_fitness", c.end_fitness},
                   {"end_rank", c.end_rank},
                   {"evaluations", c.evaluations},
                   {"rounds_moved", c.rounds_moved},
                   {"improved", c.improved()}});
  return out;
}

std::vector<ClimberSummary> ClimbersFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_array()) throw InputError(where + ": \"hc_climbers\" is " + j.type_name() + ", not an array");
  std::vector<ClimberSummary> out;
  for (const nlohmann::json& e : j) {
    try {
      ClimberSummary c;
      c.start_rank = e.at("start_rank").get<int>();
      c.start_fitness = e.at("start_fitness").get<double>();
      c.end_fitness = e.at("end_fitness").get<double>();
      c.end_rank = e.at("end_rank").get<int>();
      c.evaluations = e.at("evaluations").get<std::uint64_t>();
      c.rounds_moved = e.at("rounds_moved").get<int>();
      out.push_back(c);
    } catch (const nlohmann::json::exception& ex) {
      throw InputError(where + ": \"hc_climbers\"[" + std::to_string(out.size()) + "]: " + ex.what());
    }
  }
  return out;
}

}  // namespace cgnp
