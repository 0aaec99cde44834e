#include "dashboard/seed_overlay.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "report/seed_summary.h"

namespace cgnp {
namespace {

using nlohmann::json;

json Finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json SpreadRows(const std::vector<SeedCurve>& seeds) {
  std::map<int, std::vector<double>> by_generation;
  for (const SeedCurve& seed : seeds)
    for (const auto& [generation, max] : seed.best) by_generation[generation].push_back(max);
  json rows = json::array();
  for (const auto& [generation, values] : by_generation) {
    const report::Spread s = report::SpreadOf(values);
    rows.push_back({{"generation", generation}, {"n", s.n}, {"mean", Finite(s.mean)}, {"sd", Finite(s.sd)},
                    {"min", *std::min_element(values.begin(), values.end())}, {"max", s.best}});
  }
  return rows;
}

}  // namespace

json SeedOverlay(const std::vector<SeedCurve>& seeds) {
  if (seeds.size() < 2) return nullptr;
  json list = json::array();
  for (const SeedCurve& seed : seeds) {
    json curve = json::array();
    for (const auto& [generation, max] : seed.best) curve.push_back({generation, max});
    list.push_back({{"id", seed.id}, {"name", seed.name}, {"curve", curve}});
  }
  return {{"seeds", list}, {"spread", SpreadRows(seeds)}};
}

}  // namespace cgnp
