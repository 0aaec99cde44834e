#ifndef CGNP_UTIL_HASH_H_
#define CGNP_UTIL_HASH_H_

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace cgnp {

// 64-bit FNV-1a: content hashes of run definitions and configs (identity, not security).
inline std::uint64_t Fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

inline std::string Hex64(std::uint64_t v) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
  return buffer;
}

}  // namespace cgnp

#endif  // CGNP_UTIL_HASH_H_
