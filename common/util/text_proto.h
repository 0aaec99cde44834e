#ifndef CGNP_UTIL_TEXT_PROTO_H_
#define CGNP_UTIL_TEXT_PROTO_H_

#include <string>

#include <google/protobuf/message.h>

#include "util/text_file.h"

namespace cgnp {

// Parses protobuf text format into `message`. Throws InputError with the first problem and
// its place: "file:line:column: message". Unknown fields are errors. The text must be UTF-8,
// and the message passes CheckMessageValues (util/message_checks.h: nesting depth, UTF-8
// strings, finite numbers), so that every text-format input obeys the same rules.
void ParseTextProto(const std::string& text, const std::string& file, google::protobuf::Message* message);

// Reads and parses the text-format file at `path`.
template <typename Message>
Message ParseTextProtoFile(const std::string& path);

// The text format of `message`, as saved in files.
std::string ToTextProto(const google::protobuf::Message& message);

template <typename Message>
Message ParseTextProtoFile(const std::string& path) {
  Message message;
  ParseTextProto(ReadFile(path), path, &message);
  return message;
}

}  // namespace cgnp

#endif  // CGNP_UTIL_TEXT_PROTO_H_
