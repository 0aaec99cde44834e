#ifndef CGNP_UTIL_INPUT_ERROR_H_
#define CGNP_UTIL_INPUT_ERROR_H_

#include <stdexcept>
#include <string>

namespace cgnp {

// Bad input from a user: a file that does not parse, a value out of range, a genome of the
// wrong length. The message names the file and the place ("net.textproto:12:5: ...", or
// "net.textproto: nodes[2].connections[0]: ..."), so that a command can print it as it is
// and exit with status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace cgnp

#endif  // CGNP_UTIL_INPUT_ERROR_H_
