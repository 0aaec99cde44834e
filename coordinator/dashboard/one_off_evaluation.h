#ifndef CGNP_COORDINATOR_DASHBOARD_ONE_OFF_EVALUATION_H_
#define CGNP_COORDINATOR_DASHBOARD_ONE_OFF_EVALUATION_H_

#include <mutex>

#include "dashboard/http_server.h"
#include "dashboard/runs_json.h"

namespace cgnp {

// "Try a change" on the run page: a folder run's network with some nodes edited
// (evaluate_request.h, network_edits.h) and the network as it is, both evaluated on the same
// shots: the scenario and evaluation seed the run trained on (or the seed and shot count
// asked for), by Evaluate, the code `cgnp-worker eval` and the workers run. In-process, on
// the dashboard's host: nothing goes to the DDS workers, so it takes no DDS permissions (under
// DDS Security neither), and the answer says where it ran.
//
// POST /api/evaluate answers {id, file, where, scenario (its kind), shots (null for a scenario
// without shots), seed, scenario_text (the scenario evaluated, text format: with the seed, what
// `cgnp-worker eval --scenario` takes to check it), config_unchanged, original: {fitness,
// metrics}, edited: {fitness, metrics}, edited_text (the edited network, a network file)}.
// Errors are JSON {"error": ...}: 400 for a request that is not one (the field named), or an
// edited network that is not one (BuildNetwork's message), and as run_networks.h's for the run
// and its files; 429 while another evaluation runs (one at a time, so requests cannot pile
// work onto the host); EvaluationsOff's 403 when the dashboard was not started with --allow-eval.
class OneOffEvaluations {
 public:
  HttpResponse Answer(const DashboardView& view, const HttpRequest& request);

 private:
  std::mutex busy_;
};

// The answer to POST /api/evaluate without --allow-eval: 403, saying how to allow it.
HttpResponse EvaluationsOff();

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_ONE_OFF_EVALUATION_H_
