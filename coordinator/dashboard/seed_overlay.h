#ifndef CGNP_COORDINATOR_DASHBOARD_SEED_OVERLAY_H_
#define CGNP_COORDINATOR_DASHBOARD_SEED_OVERLAY_H_

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace cgnp {

// One seed's run of a `train --seeds N` stage, for the overlay: its best fitness per
// generation, oldest first.
struct SeedCurve {
  std::string id, name;
  std::vector<std::pair<int, double>> best;   // generation, max
};

// The runs of one stage drawn on one chart: {"seeds": [{id, name, curve: [[generation,
// max], ...]}, ...], "spread": [{generation, n, mean, sd, min, max}, ...]}, the spread of
// the seeds' max at each generation that any of them reached, over those that did (the
// mean and sample sd of report::SpreadOf; sd null below two). Null for fewer than two runs:
// nothing to overlay.
nlohmann::json SeedOverlay(const std::vector<SeedCurve>& seeds);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_SEED_OVERLAY_H_
