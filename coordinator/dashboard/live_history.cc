#include "dashboard/live_history.h"

#include <cmath>

namespace cgnp {

void LiveHistory::Add(const dds::Progress& record) {
  if (record.run_id.empty() || record.name.empty()) return;   // no run, or an instance-state change
  if (!std::isfinite(record.best) || !std::isfinite(record.mean) || record.generation < 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = points_.find(record.run_id);
  if (it == points_.end()) {
    if (points_.size() >= kMaxRuns) return;
    it = points_.emplace(record.run_id, std::vector<LivePoint>{}).first;
  }
  std::vector<LivePoint>& points = it->second;
  if (!points.empty() && record.generation <= points.back().generation) return;
  if (points.size() >= kMaxPoints) return;
  points.push_back({record.generation, record.best, record.mean});
}

std::vector<LivePoint> LiveHistory::Points(const std::string& run_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = points_.find(run_id);
  return it == points_.end() ? std::vector<LivePoint>{} : it->second;
}

}  // namespace cgnp
