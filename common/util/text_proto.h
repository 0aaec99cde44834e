#ifndef CGNP_UTIL_TEXT_PROTO_H_
#define CGNP_UTIL_TEXT_PROTO_H_

#include <string>

#include <google/protobuf/message.h>

namespace cgnp {

// Parses protobuf text format into `message`. Throws InputError with the first problem and
// its place: "file:line:column: message". Unknown fields are errors.
void ParseTextProto(const std::string& text, const std::string& file, google::protobuf::Message* message);

// The text format of `message`, as saved in files.
std::string ToTextProto(const google::protobuf::Message& message);

}  // namespace cgnp

#endif  // CGNP_UTIL_TEXT_PROTO_H_
