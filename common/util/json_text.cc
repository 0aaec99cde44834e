#include "util/json_text.h"

#include <cmath>
#include <cstdio>

namespace cgnp {
namespace {

// Bytes that are not UTF-8 (a string off the wire may hold anything) become U+FFFD rather
// than an exception: inputs are checked when read, so valid text is written as it is.
std::string Dump(const nlohmann::json& v) { return v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

void Write(const nlohmann::json& v, int indent, int depth, std::string& out) {
  const std::string pad(static_cast<size_t>(indent * (depth + 1)), ' ');
  const std::string close_pad(static_cast<size_t>(indent * depth), ' ');
  if (v.is_object() || v.is_array()) {
    const bool object = v.is_object();
    if (v.empty()) {
      out += object ? "{}" : "[]";
      return;
    }
    out += object ? "{\n" : "[\n";
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (!first) out += ",\n";
      first = false;
      out += pad;
      if (object) out += Dump(nlohmann::json(it.key())) + ": ";
      Write(*it, indent, depth + 1, out);
    }
    out += "\n" + close_pad + (object ? "}" : "]");
    return;
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (!std::isfinite(d)) {
      out += "null";
      return;
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", d);
    out += buffer;
    return;
  }
  out += Dump(v);
}

}  // namespace

std::string JsonText(const nlohmann::json& value, int indent) {
  std::string out;
  Write(value, indent, 0, out);
  return out + "\n";
}

}  // namespace cgnp
