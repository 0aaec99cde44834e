#include "util/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "util/input_error.h"

namespace cgnp {
namespace {

// Closes the descriptor when it goes.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "a special file";
}

// Opens `path` for reading without blocking and checks it is a regular file; returns the
// descriptor and its size.
int OpenRegular(const std::string& path, off_t* size) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) throw InputError(path + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int error = errno;
    ::close(fd);
    throw InputError(path + ": cannot open: " + std::strerror(error));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(path + ": is " + KindOf(st.st_mode) + ", not a regular file");
  }
  *size = st.st_size;
  return fd;
}

std::string TooLarge(const std::string& path, std::size_t max_bytes) {
  return path + ": is larger than " + std::to_string(max_bytes >> 20) + " MiB, the limit of an input file";
}

}  // namespace

std::string ReadInputFile(const std::string& path, std::size_t max_bytes) {
  off_t size = 0;
  const Descriptor file{OpenRegular(path, &size)};
  if (size < 0 || static_cast<std::size_t>(size) > max_bytes) throw InputError(TooLarge(path, max_bytes));
  std::string content;
  content.reserve(static_cast<std::size_t>(size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path + ": cannot read: " + std::strerror(errno));
    if (n == 0) break;
    if (content.size() + static_cast<std::size_t>(n) > max_bytes) throw InputError(TooLarge(path, max_bytes));
    content.append(buffer, static_cast<std::size_t>(n));
  }
  return content;
}

void CheckInputFile(const std::string& path) {
  off_t size = 0;
  const Descriptor file{OpenRegular(path, &size)};
}

}  // namespace cgnp
