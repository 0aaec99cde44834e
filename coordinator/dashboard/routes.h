#ifndef CGNP_COORDINATOR_DASHBOARD_ROUTES_H_
#define CGNP_COORDINATOR_DASHBOARD_ROUTES_H_

#include <functional>
#include <string>

#include "dashboard/http_server.h"
#include "dashboard/one_off_evaluation.h"
#include "dashboard/runs_json.h"

namespace cgnp {

// What the dashboard answers to a request that HttpServer admitted:
//   /                the runs page          /run?id=ID     a run's page
//   /app.js          the script             /style.css     the style sheet
//   /network.js      the network graph      /replay.js     the replay player
//   /try.js          the run page's "Try a change" form
//   /api/runs        RunsJson               /api/run?id=ID RunJson (404 for an unknown id)
//   /api/network?id=ID...  NetworkAnswer    /api/replay?id=ID...  ReplayAnswer (run_networks.h)
//   POST /api/evaluate     `one_off`'s answer (one_off_evaluation.h); EvaluationsOff's 403
//                          when `one_off` is null (no --allow-eval)
// a POST anywhere else, or a GET of /api/evaluate, 405; anything else 404. `view` is asked
// only by the JSON endpoints (it walks --runs); `token` is the dashboard's, "" for none, and
// goes into the pages' asset URLs.
HttpResponse AnswerDashboard(const HttpRequest& request, const std::function<DashboardView()>& view,
                             const std::string& token, OneOffEvaluations* one_off = nullptr);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_ROUTES_H_
