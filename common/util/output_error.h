#ifndef CGNP_UTIL_OUTPUT_ERROR_H_
#define CGNP_UTIL_OUTPUT_ERROR_H_

#include <stdexcept>
#include <string>

namespace cgnp {

// An output file could not be written: a full disk, a quota, a folder gone. The message
// names the file and the system's reason with its errno name ("out/checkpoint.pb.tmp.12:
// cannot write: No space left on device (ENOSPC)"); `error` is that errno, so that `train`
// can end the run cleanly (exit 3, the last checkpoint kept, the resume command printed).
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& path, const std::string& what, int error);
  int error() const { return error_; }

 private:
  int error_;
};

// "No space left on device (ENOSPC)" for ENOSPC.
std::string ErrnoText(int error);

}  // namespace cgnp

#endif  // CGNP_UTIL_OUTPUT_ERROR_H_
