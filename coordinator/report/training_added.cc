#include "report/training_added.h"

#include <cmath>

#include "util/number_text.h"

namespace cgnp::report {
namespace {

double Main(const nlohmann::json& result, const MainFigure& figure) {
  const auto it = result.find(figure.metric);
  return it != result.end() && it->is_number() ? it->get<double>() : 0.0;
}

}  // namespace

std::vector<Gain> WhatTrainingAdded(const nlohmann::json& heldout, const MainFigure& figure,
                                    const std::vector<std::string>& keys) {
  std::vector<Gain> gains;
  const auto trained = heldout.find("trained");
  if (trained == heldout.end()) return gains;
  for (const std::string& key : keys) {
    const auto other = heldout.find(key);
    if (other == heldout.end() || !other->is_object()) continue;
    gains.push_back({key, Main(*trained, figure) - Main(*other, figure)});
  }
  return gains;
}

std::string SignedDifference(double difference, const MainFigure& figure) {
  std::string magnitude = figure.rate ? Fixed(std::fabs(difference) * 100, 1) + " pp" : Significant(std::fabs(difference), 3);
  // A difference that rounds to zero is shown unsigned-positive.
  const bool negative = difference < 0 && magnitude.find_first_of("123456789") != std::string::npos;
  return (negative ? "\u2212" : "+") + magnitude;
}

}  // namespace cgnp::report
