#include "util/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include "util/input_error.h"
#include "util/input_file.h"
#include "util/output_error.h"

namespace cgnp {

std::string ReadFile(const std::string& path) { return ReadInputFile(path); }

namespace {

// Writes all of `content` to the new file `path`; the errno of the first failure, or 0.
// POSIX calls rather than a stream, so that the reason (ENOSPC above all) is known.
int WriteNew(const std::string& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return errno;
  size_t done = 0;
  int error = 0;
  while (done < content.size() && error == 0) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno != EINTR) error = errno;
    if (n > 0) done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0 && error == 0) error = errno;   // NFS and quotas may report only here
  return error;
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& content) {
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  if (const int error = WriteNew(temp, content); error != 0) {
    std::remove(temp.c_str());
    throw OutputError(temp, "cannot write", error);
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(temp.c_str());
    throw OutputError(path, "cannot replace", error);
  }
}

std::string DirectoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string JoinPath(const std::string& base_dir, const std::string& relative) {
  if (relative.empty() || relative.front() == '/' || base_dir.empty()) return relative;
  return base_dir + "/" + relative;
}

std::string ExpandEnvironment(const std::string& text, const std::string& where) {
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    const size_t open = text.find("${", i);
    if (open == std::string::npos) break;
    const size_t close = text.find('}', open);
    if (close == std::string::npos) break;
    const std::string name = text.substr(open + 2, close - open - 2);
    const char* value = std::getenv(name.c_str());
    if (!value) throw InputError(where + ": ${" + name + "} is not set");
    out += text.substr(i, open - i) + value;
    i = close + 1;
  }
  return out + text.substr(i);
}

}  // namespace cgnp
