#include "console_progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace cgnp {
namespace {

std::string Duration(double seconds) {
  if (seconds < 0) return "?";
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600) std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  return buffer;
}

}  // namespace

ConsoleProgress::ConsoleProgress() : terminal_(::isatty(STDERR_FILENO)) {}

void ConsoleProgress::Report(const dds::Progress& r) {
  char line[256];
  std::snprintf(line, sizeof line, "%-13s %4d/%-4d best %.6g mean %.6g evaluations %llu workers %d elapsed %s eta %s",
                r.phase.c_str(), r.generation, r.generations, r.best, r.mean,
                static_cast<unsigned long long>(r.evaluations_done), r.workers_alive, Duration(r.elapsed_s).c_str(),
                Duration(r.eta_s).c_str());
  if (!terminal_) {
    std::fprintf(stderr, "%s\n", line);
    return;
  }
  const int width = 24;
  const double share = r.generations > 0 ? std::min(1.0, static_cast<double>(r.generation) / r.generations) : 1.0;
  const int filled = static_cast<int>(share * width);
  std::string bar(filled, '#');
  bar.append(width - filled, '.');
  std::fprintf(stderr, "\r[%s] %s\033[K", bar.c_str(), line);
  if (r.phase == "done" || r.phase == "failed") std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

}  // namespace cgnp
