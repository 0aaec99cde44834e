#ifndef CGNP_UTIL_LOG_LIMITER_H_
#define CGNP_UTIL_LOG_LIMITER_H_

#include <chrono>
#include <cstdint>
#include <map>
#include <string>

namespace cgnp {

// Rate-limits the log lines about dropped samples, so that a flood of them cannot fill a
// disk: at most `burst` lines of one kind per `window`. The lines held back are counted, and
// the next line of that kind says how many. The counters of what was dropped are kept by the
// caller, never here. Time is passed in, so it is tested without waiting.
class LogLimiter {
 public:
  using Clock = std::chrono::steady_clock;

  explicit LogLimiter(int burst = 5, Clock::duration window = std::chrono::seconds(10));

  // Whether a line of `kind` may be written now; counts it as held back otherwise.
  bool Allow(const std::string& kind, Clock::time_point now);
  // " (N more like it not logged)" for the lines of `kind` held back since the last one
  // written, and resets that count; "" when there were none.
  std::string Suppressed(const std::string& kind);

 private:
  struct Kind {
    Clock::time_point window_start{};
    int written = 0;
    std::uint64_t held_back = 0;
  };
  int burst_;
  Clock::duration window_;
  std::map<std::string, Kind> kinds_;   // a handful of fixed kinds
};

}  // namespace cgnp

#endif  // CGNP_UTIL_LOG_LIMITER_H_
