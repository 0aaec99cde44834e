#include "util/text_proto.h"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include "util/input_error.h"
#include "util/message_checks.h"
#include "util/utf8.h"

namespace cgnp {
namespace {

// Keeps the first parse error, with its place, for one InputError.
class FirstErrorCollector : public google::protobuf::io::ErrorCollector {
 public:
  explicit FirstErrorCollector(std::string file) : file_(std::move(file)) {}
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (message_.empty())
      message_ = file_ + ":" + std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": " + message;
  }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::string message_;
};

}  // namespace

void ParseTextProto(const std::string& text, const std::string& file, google::protobuf::Message* message) {
  CheckUtf8Text(text, file);
  google::protobuf::TextFormat::Parser parser;
  parser.SetRecursionLimit(kMaxMessageDepth);
  FirstErrorCollector errors(file);
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text, message))
    throw InputError(errors.message().empty() ? file + ": does not parse as " + message->GetTypeName()
                                              : errors.message());
  CheckMessageValues(*message, file);
}

std::string ToTextProto(const google::protobuf::Message& message) {
  std::string text;
  google::protobuf::TextFormat::PrintToString(message, &text);
  return text;
}

}  // namespace cgnp
