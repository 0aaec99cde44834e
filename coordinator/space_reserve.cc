#include "space_reserve.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

#include "util/output_error.h"

namespace cgnp {

SpaceReserve::SpaceReserve(const std::string& out) : path_(out + "/.cgnp-reserve") {
  const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  // posix_fallocate allocates the blocks for real (a sparse file would reserve nothing).
  const int error = fd < 0 ? errno : ::posix_fallocate(fd, 0, kBytes);
  if (fd >= 0) ::close(fd);
  if (error == 0) return;
  error_ = path_ + ": cannot reserve space for the last outputs: " + ErrnoText(error);
  Release();
}

SpaceReserve::~SpaceReserve() { Release(); }

void SpaceReserve::Release() {
  if (path_.empty()) return;
  ::unlink(path_.c_str());
  path_.clear();
}

}  // namespace cgnp
