#ifndef CGNP_COORDINATOR_REPORT_TRAINING_ADDED_H_
#define CGNP_COORDINATOR_REPORT_TRAINING_ADDED_H_

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/heldout.h"

namespace cgnp::report {

// What training added: on the stage's main held-out figure, final ("trained") minus each other
// controller of heldout.json, in the figure's raw unit (a share for rates).
struct Gain {
  std::string key;
  double difference = 0;
};

// One Gain per key of `keys` that heldout.json has (keys it lacks, as a gen0_best of an older
// folder, are left out), in the order given.
std::vector<Gain> WhatTrainingAdded(const nlohmann::json& heldout, const MainFigure& figure,
                                    const std::vector<std::string>& keys);

// A difference as the report prints it, signed: "+1.2 pp" (percentage points) for a rate,
// "+0.00123" (three significant digits) otherwise; "−" (U+2212) for negatives, "0" as "+0.0 pp".
std::string SignedDifference(double difference, const MainFigure& figure);

}  // namespace cgnp::report

#endif  // CGNP_COORDINATOR_REPORT_TRAINING_ADDED_H_
