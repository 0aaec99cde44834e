#include "util/log_limiter.h"

namespace cgnp {

LogLimiter::LogLimiter(int burst, Clock::duration window) : burst_(burst), window_(window) {}

bool LogLimiter::Allow(const std::string& kind, Clock::time_point now) {
  Kind& k = kinds_[kind];
  if (k.written == 0 || now - k.window_start >= window_) {
    k.window_start = now;
    k.written = 0;
  }
  if (k.written >= burst_) {
    ++k.held_back;
    return false;
  }
  ++k.written;
  return true;
}

std::string LogLimiter::Suppressed(const std::string& kind) {
  Kind& k = kinds_[kind];
  if (k.held_back == 0) return "";
  const std::string text = " (" + std::to_string(k.held_back) + " more like it not logged)";
  k.held_back = 0;
  return text;
}

}  // namespace cgnp
