#include "util/big_uint.h"

#include <cstdio>

namespace cgnp {
namespace {
constexpr std::uint32_t kBase = 1000000000u;
}

BigUint::BigUint(std::uint64_t value) {
  while (value > 0) {
    limbs_.push_back(static_cast<std::uint32_t>(value % kBase));
    value /= kBase;
  }
}

BigUint& BigUint::operator*=(std::uint64_t factor) {
  // Split the factor into base-10^9 digits too, so every partial product fits in 128 bits.
  BigUint other(factor);
  std::vector<unsigned __int128> acc(limbs_.size() + other.limbs_.size() + 1, 0);
  for (size_t i = 0; i < limbs_.size(); ++i)
    for (size_t j = 0; j < other.limbs_.size(); ++j)
      acc[i + j] += static_cast<unsigned __int128>(limbs_[i]) * other.limbs_[j];
  std::vector<std::uint32_t> result;
  unsigned __int128 carry = 0;
  for (auto digit : acc) {
    carry += digit;
    result.push_back(static_cast<std::uint32_t>(carry % kBase));
    carry /= kBase;
  }
  while (!result.empty() && result.back() == 0) result.pop_back();
  limbs_ = std::move(result);
  return *this;
}

std::string BigUint::ToDecimal() const {
  if (limbs_.empty()) return "0";
  std::string out = std::to_string(limbs_.back());
  char digits[16];
  for (size_t i = limbs_.size() - 1; i-- > 0;) {
    std::snprintf(digits, sizeof digits, "%09u", limbs_[i]);
    out += digits;
  }
  return out;
}

}  // namespace cgnp
