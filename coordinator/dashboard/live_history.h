#ifndef CGNP_COORDINATOR_DASHBOARD_LIVE_HISTORY_H_
#define CGNP_COORDINATOR_DASHBOARD_LIVE_HISTORY_H_

#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "dds/progress.h"

namespace cgnp {

// One point of a live run's curve, as cgnp_progress gave it: the topic carries a run's best
// and mean of the latest generation only (no minimum), and keeps the last record only, so a
// dashboard draws from the records it saw itself.
struct LivePoint {
  int generation = 0;
  double best = 0;
  double mean = 0;

  bool operator==(const LivePoint&) const = default;
};

// The points of every live run seen, by run id. A record adds a point only when its
// generation is past the run's last one and its numbers are finite, so a repeated or
// forged sample cannot move a curve backwards or poison it; runs and points are bounded so
// that a flood of samples cannot exhaust memory. Safe to use from several threads (the DDS
// thread adds, the HTTP threads read).
class LiveHistory {
 public:
  static constexpr std::size_t kMaxRuns = 1000;
  static constexpr std::size_t kMaxPoints = 100000;

  void Add(const dds::Progress& record);

  // The run's points, oldest first; empty for a run never seen.
  std::vector<LivePoint> Points(const std::string& run_id) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<LivePoint>> points_;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_LIVE_HISTORY_H_
