#include "util/output_error.h"

#include <cstring>

namespace cgnp {

std::string ErrnoText(int error) {
  const char* name = ::strerrorname_np(error);   // glibc 2.32; nullptr for an unknown error
  return std::string(std::strerror(error)) + " (" + (name ? name : "errno " + std::to_string(error)) + ")";
}

OutputError::OutputError(const std::string& path, const std::string& what, int error)
    : std::runtime_error(path + ": " + what + ": " + ErrnoText(error)), error_(error) {}

}  // namespace cgnp
