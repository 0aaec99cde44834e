#ifndef CGNP_UTIL_INPUT_FILE_H_
#define CGNP_UTIL_INPUT_FILE_H_

#include <cstddef>
#include <string>

namespace cgnp {

// Reading a file a user named as input (a config, network, scenario, genome, DDS config...).
// The contract, the same for every input:
//   - only a regular file is read: a folder, a device (/dev/zero), a FIFO or a socket is
//     refused before any byte is read, and opening never blocks (O_NONBLOCK), so no input
//     can hang a program;
//   - at most `max_bytes` are read: a larger file is refused, so no input can fill memory;
//   - every refusal throws InputError "PATH: why" (the path as given).

// The largest input file read by default: far above any real config, network or genome.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

// The whole content of the regular file `path`, at most `max_bytes` long.
std::string ReadInputFile(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes);

// Throws as ReadInputFile would when `path` is not a readable regular file, without reading it.
void CheckInputFile(const std::string& path);

}  // namespace cgnp

#endif  // CGNP_UTIL_INPUT_FILE_H_
