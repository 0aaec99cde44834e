#include "util/utf8.h"

#include <cstdio>

#include "util/input_error.h"

namespace cgnp {

std::optional<std::size_t> FirstInvalidUtf8(std::string_view text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    unsigned char lo = 0x80, hi = 0xBF;   // the allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      length = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3;
      if (c == 0xE0) lo = 0xA0;   // overlong
      if (c == 0xED) hi = 0x9F;   // surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4;
      if (c == 0xF0) lo = 0x90;   // overlong
      if (c == 0xF4) hi = 0x8F;   // above U+10FFFF
    } else {
      return i;
    }
    if (i + length > n || s[i + 1] < lo || s[i + 1] > hi) return i;
    for (std::size_t k = 2; k < length; ++k)
      if (s[i + k] < 0x80 || s[i + k] > 0xBF) return i;
    i += length;
  }
  return std::nullopt;
}

void CheckUtf8Text(std::string_view text, const std::string& file) {
  const std::optional<std::size_t> bad = FirstInvalidUtf8(text);
  if (!bad) return;
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < *bad; ++i)
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[*bad]));
  throw InputError(file + ":" + std::to_string(line) + ":" + std::to_string(*bad - line_start + 1) +
                   ": not valid UTF-8 (byte " + byte + ")");
}

}  // namespace cgnp
