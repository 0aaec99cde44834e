#ifndef CGNP_UTIL_RANDOM_H_
#define CGNP_UTIL_RANDOM_H_

#include <array>
#include <cstdint>

namespace cgnp {

// A seeded pseudo-random generator (xoshiro256**, seeded through SplitMix64) whose output
// is fixed by this code alone, unlike the standard library's distributions, which differ
// between library versions: the same seed gives the same draws on every machine.
class Random {
 public:
  explicit Random(std::uint64_t seed);

  std::uint64_t Next();
  // Uniform in [0, 1), 53 random bits.
  double Uniform01();
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  // Uniform in 0 .. n - 1 (n > 0), without modulo bias.
  std::uint64_t Below(std::uint64_t n);
  // True with probability p.
  bool Chance(double p) { return Uniform01() < p; }

  // A seed for an independent stream, derived from `seed` and a stream number.
  static std::uint64_t Derive(std::uint64_t seed, std::uint64_t stream);

  // The generator's state, for checkpoints: restoring it continues the same sequence.
  std::array<std::uint64_t, 4> state() const { return {s_[0], s_[1], s_[2], s_[3]}; }
  void set_state(const std::array<std::uint64_t, 4>& state) {
    for (int i = 0; i < 4; ++i) s_[i] = state[i];
  }

 private:
  std::uint64_t s_[4];
};

}  // namespace cgnp

#endif  // CGNP_UTIL_RANDOM_H_
