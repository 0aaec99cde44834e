#ifndef CGNP_UTIL_MESSAGE_CHECKS_H_
#define CGNP_UTIL_MESSAGE_CHECKS_H_

#include <string>

#include <google/protobuf/message.h>

namespace cgnp {

// The checks every protobuf message read from a file passes, whatever its type (configs,
// scenarios, networks), so that what is accepted in-process is accepted over DDS and by the
// JSON outputs, and no value is silently meaningless:
//   - nesting at most kMaxMessageDepth messages deep: the limit of protobuf's binary parser,
//     which workers use on the run definition (the text parser gets the same limit, so a deep
//     file is refused with its place instead of overflowing the stack);
//   - every `string` field valid UTF-8 (protobuf refuses to serialize or parse it otherwise);
//   - every double and float finite: no NaN and no infinity in any input.
inline constexpr int kMaxMessageDepth = 100;

// Throws InputError "FILE: FIELD.PATH: what" (e.g. "c.textproto: dispatch.reassign_bound_s:
// inf is not a finite number", "n.textproto: nodes[2].name: not valid UTF-8") at the first
// value that breaks a rule.
void CheckMessageValues(const google::protobuf::Message& message, const std::string& file);

}  // namespace cgnp

#endif  // CGNP_UTIL_MESSAGE_CHECKS_H_
