#ifndef CGNP_UTIL_UTF8_H_
#define CGNP_UTIL_UTF8_H_

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace cgnp {

// UTF-8 checks of input text. Valid means well-formed UTF-8 as protobuf and JSON require it:
// no stray continuation bytes, no overlong forms, no surrogates (U+D800..U+DFFF), nothing
// above U+10FFFF. Every string that reaches a worker over DDS or a JSON output must pass,
// so inputs are checked when they are read, not when they are sent.

// The offset of the first byte of the first invalid sequence in `text`, or nullopt when
// `text` is valid UTF-8.
std::optional<std::size_t> FirstInvalidUtf8(std::string_view text);

// Throws InputError "FILE:LINE:COLUMN: not valid UTF-8 (byte 0xNN)" (1-based, the column
// counted in bytes) when `text`, the content of `file`, is not valid UTF-8.
void CheckUtf8Text(std::string_view text, const std::string& file);

}  // namespace cgnp

#endif  // CGNP_UTIL_UTF8_H_
