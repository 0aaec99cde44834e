#include "dashboard/live_history.h"

#include <cmath>

namespace cgnp {
namespace {

bool Valid(const dds::GenerationMsg& s) {
  return !s.run_id.empty() && s.generation >= 0 && std::isfinite(s.best) && std::isfinite(s.mean) &&
         std::isfinite(s.min);
}

std::size_t PointsOf(const std::map<std::string, std::vector<LivePoint>>& series) {
  std::size_t n = 0;
  for (const auto& [participant, points] : series) n += points.size();
  return n;
}

}  // namespace

LiveHistory::Run* LiveHistory::Find(const std::string& run_id) {
  if (const auto it = runs_.find(run_id); it != runs_.end()) return &it->second;
  if (runs_.size() >= kMaxRuns) {
    auto unbound = runs_.begin();
    while (unbound != runs_.end() && !unbound->second.bound.empty()) ++unbound;
    if (unbound == runs_.end()) return nullptr;
    Forget(unbound);
  }
  return &runs_[run_id];
}

void LiveHistory::Forget(std::map<std::string, Run>::iterator it) {
  points_ -= PointsOf(it->second.series);
  runs_.erase(it);
}

void LiveHistory::Bind(const std::string& run_id, const std::string& participant) {
  if (run_id.empty() || participant.empty()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  Run* run = Find(run_id);
  if (run == nullptr || !run->bound.empty()) return;
  run->bound = participant;
  for (auto it = run->series.begin(); it != run->series.end();) {
    if (it->first == participant) {
      ++it;
    } else {
      points_ -= it->second.size();
      it = run->series.erase(it);
    }
  }
}

bool LiveHistory::Bound(const std::string& run_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = runs_.find(run_id);
  return it != runs_.end() && !it->second.bound.empty();
}

void LiveHistory::Add(const std::string& participant, const dds::GenerationMsg& sample) {
  if (participant.empty() || !Valid(sample)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (points_ >= kMaxPoints) return;
  Run* run = Find(sample.run_id);
  if (run == nullptr) return;
  if (!run->bound.empty() && run->bound != participant) return;
  auto it = run->series.find(participant);
  if (it == run->series.end()) {
    if (run->series.size() >= kMaxWritersPerRun) return;
    it = run->series.emplace(participant, std::vector<LivePoint>{}).first;
  }
  std::vector<LivePoint>& points = it->second;
  if (!points.empty() && sample.generation <= points.back().generation) return;
  points.push_back({sample.generation, sample.best, sample.mean, sample.min, sample.phase == "hill_climbing"});
  ++points_;
}

std::vector<LivePoint> LiveHistory::Points(const std::string& run_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = runs_.find(run_id);
  if (it == runs_.end() || it->second.bound.empty()) return {};
  const auto series = it->second.series.find(it->second.bound);
  return series == it->second.series.end() ? std::vector<LivePoint>{} : series->second;
}

std::size_t LiveHistory::point_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return points_;
}

}  // namespace cgnp
