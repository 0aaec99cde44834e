#include "util/message_checks.h"

#include <cmath>
#include <vector>

#include <google/protobuf/descriptor.h>

#include "util/input_error.h"
#include "util/utf8.h"

namespace cgnp {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

std::string FieldPath(const std::string& prefix, const FieldDescriptor* field, int index) {
  std::string path = prefix.empty() ? field->name() : prefix + "." + field->name();
  if (index >= 0) path += "[" + std::to_string(index) + "]";
  return path;
}

std::string NumberText(double v) {
  if (std::isnan(v)) return "nan";
  return v > 0 ? "inf" : "-inf";
}

void Check(const Message& message, const std::string& file, const std::string& prefix, int depth) {
  if (depth > kMaxMessageDepth)
    throw InputError(file + ": " + prefix + ": nested more than " + std::to_string(kMaxMessageDepth) +
                     " messages deep");
  const Reflection* reflection = message.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  reflection->ListFields(message, &fields);
  for (const FieldDescriptor* field : fields) {
    const bool repeated = field->is_repeated();
    const int count = repeated ? reflection->FieldSize(message, field) : 1;
    for (int i = 0; i < count; ++i) {
      const int index = repeated ? i : -1;
      switch (field->cpp_type()) {
        case FieldDescriptor::CPPTYPE_MESSAGE: {
          const Message& sub = repeated ? reflection->GetRepeatedMessage(message, field, i)
                                        : reflection->GetMessage(message, field);
          Check(sub, file, FieldPath(prefix, field, index), depth + 1);
          break;
        }
        case FieldDescriptor::CPPTYPE_STRING: {
          if (field->type() != FieldDescriptor::TYPE_STRING) break;   // bytes may hold anything
          std::string scratch;
          const std::string& value = repeated ? reflection->GetRepeatedStringReference(message, field, i, &scratch)
                                              : reflection->GetStringReference(message, field, &scratch);
          if (FirstInvalidUtf8(value))
            throw InputError(file + ": " + FieldPath(prefix, field, index) + ": not valid UTF-8");
          break;
        }
        case FieldDescriptor::CPPTYPE_DOUBLE:
        case FieldDescriptor::CPPTYPE_FLOAT: {
          const double value =
              field->cpp_type() == FieldDescriptor::CPPTYPE_DOUBLE
                  ? (repeated ? reflection->GetRepeatedDouble(message, field, i) : reflection->GetDouble(message, field))
                  : (repeated ? reflection->GetRepeatedFloat(message, field, i) : reflection->GetFloat(message, field));
          if (!std::isfinite(value))
            throw InputError(file + ": " + FieldPath(prefix, field, index) + ": " + NumberText(value) +
                             " is not a finite number");
          break;
        }
        default:
          break;
      }
    }
  }
}

}  // namespace

void CheckMessageValues(const Message& message, const std::string& file) { Check(message, file, "", 0); }

}  // namespace cgnp
