#ifndef CGNP_COORDINATOR_DASHBOARD_EVALUATE_REQUEST_H_
#define CGNP_COORDINATOR_DASHBOARD_EVALUATE_REQUEST_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace cgnp {

// The body of POST /api/evaluate (one_off_evaluation.h), JSON:
//   {"id": "folder/<run>",           the run whose network is edited
//    "network": "best.textproto",    optional: a network file of its folder (default its first)
//    "seed": S,                      optional: a whole number, or its digits as a string (JavaScript's
//                                    numbers stop being exact at 2^53); default the run's evaluation seed
//    "shots": N,                     optional, shot scenarios only: 1..kMaxEvaluateShots; default the
//                                    scenario's own, at most kMaxEvaluateShots
//    "edits": [...]}                 network_edits.h; [] evaluates the network as it is, twice
struct EvaluateRequest {
  std::string id;
  std::string network;
  std::optional<std::uint64_t> seed;
  std::optional<int> shots;
  nlohmann::json edits = nlohmann::json::array();
};

// What bounds one request's work: both networks play at most this many shots (a keeper's
// held-out evaluation is 1000), and a body is at most kMaxEvaluateBodyBytes.
inline constexpr int kMaxEvaluateShots = 1000;
inline constexpr std::size_t kMaxEvaluateBodyBytes = 64 * 1024;

// Parses and checks the body. Throws InputError with one message naming the field and what
// is wrong ("seed: must be a whole number from 0 to 18446744073709551615"; "body: not JSON:
// ..."; "colour: not a field of an evaluation request (id, network, seed, shots, edits)").
// The edits are checked against the network later (EditNetwork).
EvaluateRequest ParseEvaluateRequest(const std::string& body);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_EVALUATE_REQUEST_H_
