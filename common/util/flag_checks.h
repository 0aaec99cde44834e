#ifndef CGNP_UTIL_FLAG_CHECKS_H_
#define CGNP_UTIL_FLAG_CHECKS_H_

// Checks of command-line values (CLI11 validators) that both programs share, so that a flag
// is refused rather than silently converted: CLI11 reads "-1" into an unsigned option as
// 18446744073709551615 and a number past 2^64 wrapped, and its Range accepts NaN. A refusal
// is CLI11's error ("--seed: ..."), exit status 2. Bounds are printed as written, readably
// (CLI11's own PositiveNumber prints a 309-digit maximum). Header-only: CLI11 is a
// dependency of the programs, not of the libraries.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>

namespace cgnp {

// CLI11's failure message in one line, "PROGRAM: --flag: what (see --help)", as every input
// error is one line; set on the top App before parsing.
inline void UseOneLineFlagErrors(CLI::App& app, const std::string& program) {
  app.failure_message([program](const CLI::App*, const CLI::Error& e) {
    return program + ": " + e.what() + " (see --help)\n";
  });
}

// A whole number in 0..2^64-1, in decimal digits only (no sign, no spaces).
inline CLI::Validator UnsignedInteger64() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (text.empty() || text.front() == '+' || error == std::errc::invalid_argument || stop != end)
          return "'" + text + "' is not a whole number in 0..18446744073709551615";
        if (error == std::errc::result_out_of_range) return text + " is above 18446744073709551615";
        return "";
      },
      "UINT64");
}

// A finite number in [lo, hi] ("nan", "inf" and values outside are refused).
inline CLI::Validator FiniteRange(double lo, double hi) {
  auto show = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return std::string(buffer);
  };
  const std::string range = "[" + show(lo) + ", " + show(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        double value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (text.empty() || error != std::errc() || stop != end || !std::isfinite(value))
          return "'" + text + "' is not a finite number in " + range;
        if (value < lo || value > hi) return text + " is not in " + range;
        return "";
      },
      "NUMBER in " + range);
}

}  // namespace cgnp

#endif  // CGNP_UTIL_FLAG_CHECKS_H_
