#ifndef CGNP_UTIL_BIG_UINT_H_
#define CGNP_UTIL_BIG_UINT_H_

#include <cstdint>
#include <string>
#include <vector>

namespace cgnp {

// An unsigned integer of any size, just enough to count solution spaces exactly (they pass
// 10^70): start at a value, multiply by 64-bit factors, print in decimal.
class BigUint {
 public:
  explicit BigUint(std::uint64_t value = 0);

  BigUint& operator*=(std::uint64_t factor);
  std::string ToDecimal() const;

 private:
  // Base 10^9 digits, least significant first; empty means zero.
  std::vector<std::uint32_t> limbs_;
};

}  // namespace cgnp

#endif  // CGNP_UTIL_BIG_UINT_H_
