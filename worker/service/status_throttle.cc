#include "service/status_throttle.h"

#include <algorithm>
#include <cstdlib>

namespace cgnp {

bool StatusThrottle::Changed(int in_hand, std::uint64_t dropped) const {
  return (in_hand == 0) != (last_in_hand_ == 0) || std::abs(in_hand - last_in_hand_) >= std::max(1, capacity_ / 4) ||
         dropped != last_dropped_;
}

bool StatusThrottle::Due(int in_hand, Clock::time_point now, std::uint64_t dropped) const {
  const bool significant = !written_ || Changed(in_hand, dropped);
  const auto since = now - last_time_;
  return since >= kHeartbeat || (significant && since >= kMinInterval);
}

void StatusThrottle::Written(int in_hand, Clock::time_point now, std::uint64_t dropped) {
  written_ = true;
  last_in_hand_ = in_hand;
  last_dropped_ = dropped;
  last_time_ = now;
}

StatusThrottle::Clock::time_point StatusThrottle::NextDue(int in_hand, std::uint64_t dropped) const {
  Clock::time_point due = last_time_ + kHeartbeat;
  if (Changed(in_hand, dropped)) due = std::min(due, last_time_ + kMinInterval);
  return due;
}

}  // namespace cgnp
