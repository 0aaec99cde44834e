#ifndef CGNP_COORDINATOR_PROGRESS_H_
#define CGNP_COORDINATOR_PROGRESS_H_

#include <cstdint>
#include <string>

namespace cgnp {

// Where a run stands, after each generation or hill-climbing round.
struct ProgressReport {
  std::string phase;            // waiting, ga, hill_climbing, done, failed, interrupted
  int generation = 0;           // GA generation, or G + hill-climbing round
  int generations = 0;          // G
  double best = 0;
  double mean = 0;
  std::uint64_t evaluations_done = 0;
  std::uint64_t evaluations_total = 0;   // P x (G + 1), the GA's share
  int workers_alive = 0;
  double elapsed_s = 0;
  double eta_s = -1;            // -1: unknown
  std::string message;
};

// Receives every report: a terminal bar, log lines, the DDS progress topic.
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual void Report(const ProgressReport& report) = 0;
};

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_PROGRESS_H_
