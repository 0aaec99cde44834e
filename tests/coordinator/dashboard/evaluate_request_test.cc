// ParseEvaluateRequest: the body of POST /api/evaluate read field by field, and every body
// that is not a request refused with one message naming the field and what is wrong.
#include "dashboard/evaluate_request.h"

#include <gtest/gtest.h>

#include "util/input_error.h"

namespace cgnp {
namespace {

std::string Refusal(const std::string& body) {
  try {
    ParseEvaluateRequest(body);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(EvaluateRequestTest, ReadsEveryField) {
  const EvaluateRequest r = ParseEvaluateRequest(
      R"({"id": "folder/keeper", "network": "ga_best.textproto", "seed": "18446744073709551615", "shots": 7,
          "edits": [{"node": "nodes[1]", "compare": 3}]})");
  EXPECT_EQ(r.id, "folder/keeper");
  EXPECT_EQ(r.network, "ga_best.textproto");
  EXPECT_EQ(r.seed, UINT64_MAX) << "a seed beyond JavaScript's exact integers, as digits";
  EXPECT_EQ(r.shots, 7);
  EXPECT_EQ(r.edits.size(), 1u);
  const EvaluateRequest least = ParseEvaluateRequest(R"({"id": "folder/keeper", "seed": 12})");
  EXPECT_EQ(least.seed, 12u);
  EXPECT_EQ(least.shots, std::nullopt);
  EXPECT_EQ(least.network, "");
  EXPECT_TRUE(least.edits.is_array() && least.edits.empty());
}

TEST(EvaluateRequestTest, RefusesEveryMalformedBodyNamingTheField) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "body: not JSON"},
      {"{\"id\": ", "body: not JSON"},
      {"[]", "body: must be a JSON object"},
      {"{}", "id: missing"},
      {R"({"id": 3})", "id: must be a string"},
      {R"({"id": "folder/k", "network": ["a"]})", "network: must be a string"},
      {R"({"id": "folder/k", "seed": -1})", "seed: must be a whole number from 0 to 18446744073709551615"},
      {R"({"id": "folder/k", "seed": 1.5})", "seed: must be a whole number"},
      {R"({"id": "folder/k", "seed": "18446744073709551616"})", "seed: must be a whole number"},
      {R"({"id": "folder/k", "seed": "12x"})", "(\"12x\" is not)"},
      {R"({"id": "folder/k", "seed": ""})", "seed: must be a whole number"},
      {R"({"id": "folder/k", "shots": 0})", "shots: must be a whole number from 1 to 1000"},
      {R"({"id": "folder/k", "shots": 1001})", "shots: must be a whole number from 1 to 1000"},
      {R"({"id": "folder/k", "shots": "7"})", "shots: must be a whole number from 1 to 1000"},
      {R"({"id": "folder/k", "colour": 1})", "colour: not a field of an evaluation request (id, network, seed, shots, edits)"},
      {std::string(20, '[') + std::string(20, ']'), "body: nested deeper than 16"},
      {R"({"id": "folder/k", "edits": [)" + std::string(kMaxEvaluateBodyBytes, ' ') + "]}", "body: 65"},
  };
  for (const auto& [body, message] : cases)
    EXPECT_NE(Refusal(body).find(message), std::string::npos) << body.substr(0, 80) << "\n  said: " << Refusal(body);
  // Brackets inside strings are not nesting.
  EXPECT_EQ(Refusal(R"({"id": ")" + std::string(40, '[') + R"("})"), "");
}

}  // namespace
}  // namespace cgnp
