#ifndef CGNP_UTIL_TEXT_FILE_H_
#define CGNP_UTIL_TEXT_FILE_H_

#include <string>

namespace cgnp {

// Returns the whole content of `path`; throws InputError naming the file when it cannot be
// read. ReadInputFile (util/input_file.h): regular files only, never blocking, bounded size.
std::string ReadFile(const std::string& path);

// Writes `content` to `path` through a temporary file in the same folder and a rename, so
// that readers see either the old file or the complete new one, never half of it. Throws
// OutputError (util/output_error.h) naming the file and the reason on failure.
void WriteFileAtomically(const std::string& path, const std::string& content);

// The folder part of `path` ("a/b/c.txt" -> "a/b", "c.txt" -> ".").
std::string DirectoryOf(const std::string& path);

// `relative` resolved against `base_dir`, unless it is absolute.
std::string JoinPath(const std::string& base_dir, const std::string& relative);

// `text` with every ${NAME} replaced by the environment variable NAME. Throws InputError
// ("<where>: ${NAME} is not set") for a variable that is not set.
std::string ExpandEnvironment(const std::string& text, const std::string& where);

}  // namespace cgnp

#endif  // CGNP_UTIL_TEXT_FILE_H_
