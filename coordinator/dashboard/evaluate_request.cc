#include "dashboard/evaluate_request.h"

#include <algorithm>

#include "util/input_error.h"

namespace cgnp {
namespace {

using nlohmann::json;

// Deeper than any request needs: refused before parsing, so that no nesting a body could
// hold reaches the recursion of a JSON value's copies and destruction.
constexpr int kMaxDepth = 16;

// The deepest nesting of [ and { in `text`, outside strings.
int NestingDepth(const std::string& text) {
  int depth = 0, deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

std::string Text(const json& value, const char* key) {
  if (!value.is_string()) throw InputError(std::string(key) + ": must be a string");
  return value.get<std::string>();
}

std::uint64_t Seed(const json& value) {
  const std::string what = "seed: must be a whole number from 0 to 18446744073709551615";
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  if (!value.is_string()) throw InputError(what);
  const std::string digits = value.get<std::string>();
  if (digits.empty() || digits.size() > 20 || digits.find_first_not_of("0123456789") != std::string::npos ||
      (digits.size() == 20 && digits > "18446744073709551615"))
    throw InputError(what + " (\"" + digits.substr(0, 40) + "\" is not)");
  return std::stoull(digits);
}

int Shots(const json& value) {
  if (!value.is_number_integer() || value.get<long long>() < 1 || value.get<long long>() > kMaxEvaluateShots)
    throw InputError("shots: must be a whole number from 1 to " + std::to_string(kMaxEvaluateShots) +
                     " (a one-off evaluation is bounded)");
  return value.get<int>();
}

}  // namespace

EvaluateRequest ParseEvaluateRequest(const std::string& body) {
  if (body.size() > kMaxEvaluateBodyBytes)
    throw InputError("body: " + std::to_string(body.size()) + " bytes, at most " + std::to_string(kMaxEvaluateBodyBytes));
  if (NestingDepth(body) > kMaxDepth)
    throw InputError("body: nested deeper than " + std::to_string(kMaxDepth) + " (an edit's connections sit at depth 4)");
  json value;
  try {
    value = json::parse(body, nullptr, true);
  } catch (const json::parse_error& e) {
    throw InputError(std::string("body: not JSON: ") + e.what());
  }
  if (!value.is_object()) throw InputError("body: must be a JSON object {\"id\": ..., \"edits\": [...]}");
  EvaluateRequest request;
  for (const auto& [key, field] : value.items()) {
    if (key == "id") request.id = Text(field, "id");
    else if (key == "network") request.network = Text(field, "network");
    else if (key == "seed") request.seed = Seed(field);
    else if (key == "shots") request.shots = Shots(field);
    else if (key == "edits") request.edits = field;
    else throw InputError(key.substr(0, 40) + ": not a field of an evaluation request (id, network, seed, shots, edits)");
  }
  if (request.id.empty()) throw InputError("id: missing: the run whose network is edited (\"folder/...\")");
  return request;
}

}  // namespace cgnp
