#ifndef CGNP_COORDINATOR_DASHBOARD_LIVE_HISTORY_H_
#define CGNP_COORDINATOR_DASHBOARD_LIVE_HISTORY_H_

#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "dds/messages.h"

namespace cgnp {

// One point of a live run's curve: a cgnp_generation sample (a generations.csv row).
struct LivePoint {
  int generation = 0;
  double max = 0;
  double mean = 0;
  double min = 0;
  bool hill_climbing = false;

  bool operator==(const LivePoint&) const = default;
};

// The curves of the live runs, from cgnp_generation. Anyone on the domain can write samples
// under a run's id, so a run's curve is told by one participant only: the one that first
// wrote the run's progress (ProgressTable's first writer), bound with Bind. Samples may come
// before that record does (the topics are apart), so each participant's points are kept
// apart until the run is bound, then only the bound one's. A point is taken only when its
// numbers are finite and its generation is past its series' last one; runs, participants
// per run and points in all are bounded, so a flood cannot exhaust memory (a full table
// makes room by forgetting a run never bound). Safe to use from several threads (the DDS
// thread adds, the HTTP threads read).
class LiveHistory {
 public:
  static constexpr std::size_t kMaxRuns = 1000;
  static constexpr std::size_t kMaxWritersPerRun = 4;   // before the run is bound
  static constexpr std::size_t kMaxPoints = 1000000;    // in all

  // Binds `run_id` to `participant` (a GUID, GuidText), the first time only: later calls
  // change nothing. Forgets every other participant's points of the run.
  void Bind(const std::string& run_id, const std::string& participant);

  bool Bound(const std::string& run_id) const;

  // Adds `sample` to the series its writer's `participant` has of the run.
  void Add(const std::string& participant, const dds::GenerationMsg& sample);

  // The run's curve, oldest first: its bound participant's points; empty for a run never
  // bound or never seen.
  std::vector<LivePoint> Points(const std::string& run_id) const;

  std::size_t point_count() const;

 private:
  struct Run {
    std::string bound;                                       // "" until Bind
    std::map<std::string, std::vector<LivePoint>> series;    // by participant
  };

  // The run's entry, made if there is room (nullptr if not).
  Run* Find(const std::string& run_id);
  void Forget(std::map<std::string, Run>::iterator it);

  mutable std::mutex mutex_;
  std::map<std::string, Run> runs_;
  std::size_t points_ = 0;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_LIVE_HISTORY_H_
