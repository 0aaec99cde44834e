#ifndef CGNP_CGNP_TIME_COST_H_
#define CGNP_CGNP_TIME_COST_H_

#include <cstdint>

namespace cgnp {

// Node time costs and allowances in integer units of a millionth of the per-execution
// allowance, so that time arithmetic is exact: in doubles 1 - 0.9 >= 0.1 is false, and a
// node that should fit would wait for the next execution.
using Ticks = std::int64_t;

inline constexpr Ticks kTicksPerAllowance = 1'000'000;

inline double TicksToAllowance(Ticks t) { return static_cast<double>(t) / kTicksPerAllowance; }

}  // namespace cgnp

#endif  // CGNP_CGNP_TIME_COST_H_
