#ifndef CGNP_WORKER_SERVICE_STATUS_THROTTLE_H_
#define CGNP_WORKER_SERVICE_STATUS_THROTTLE_H_

#include <chrono>
#include <cstdint>

namespace cgnp {

// When the worker publishes its WorkerStatus: when the tasks in hand cross zero or change by
// a quarter of the capacity since the last status (at most every 100 ms), and at least every
// 2 s anyway (a heartbeat, so the coordinator's view of in_hand catches up); also when the
// count of samples dropped changed (at most every 100 ms), so an attack shows while it goes
// on. The first status is always due. Time is passed in.
class StatusThrottle {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr Clock::duration kMinInterval = std::chrono::milliseconds(100);
  static constexpr Clock::duration kHeartbeat = std::chrono::seconds(2);

  explicit StatusThrottle(int capacity) : capacity_(capacity) {}

  // Whether a status with `in_hand` tasks and `dropped` samples dropped is due at `now`.
  bool Due(int in_hand, Clock::time_point now, std::uint64_t dropped = 0) const;
  // A status with `in_hand` and `dropped` was written at `now`.
  void Written(int in_hand, Clock::time_point now, std::uint64_t dropped = 0);
  // When the next status falls due if in_hand and dropped stay as they are (may be in the past).
  Clock::time_point NextDue(int in_hand, std::uint64_t dropped = 0) const;

  bool written() const { return written_; }

 private:
  // Whether `in_hand` differs enough from the last status's, or `dropped` at all.
  bool Changed(int in_hand, std::uint64_t dropped) const;

  int capacity_;
  bool written_ = false;
  int last_in_hand_ = 0;
  std::uint64_t last_dropped_ = 0;
  Clock::time_point last_time_{};
};

}  // namespace cgnp

#endif  // CGNP_WORKER_SERVICE_STATUS_THROTTLE_H_
