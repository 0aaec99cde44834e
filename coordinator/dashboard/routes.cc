#include "dashboard/routes.h"

#include "dashboard/pages.h"
#include "dashboard/run_lookup.h"
#include "dashboard/run_networks.h"
#include "util/json_text.h"

namespace cgnp {
namespace {

constexpr char kHtml[] = "text/html; charset=utf-8";
constexpr char kJson[] = "application/json";
constexpr char kScript[] = "text/javascript; charset=utf-8";

HttpResponse Json(const nlohmann::json& value) { return {200, kJson, JsonText(value, 0)}; }

HttpResponse NotFound(const std::string& what) { return {404, "text/plain; charset=utf-8", what + "\n"}; }

}  // namespace

HttpResponse AnswerDashboard(const HttpRequest& request, const std::function<DashboardView()>& view,
                             const std::string& token, OneOffEvaluations* one_off) {
  const std::string asset_query = token.empty() ? "" : "?token=" + token;
  const std::string& path = request.path;
  if (path == "/api/evaluate" && request.method == "POST")
    return one_off == nullptr ? EvaluationsOff() : one_off->Answer(view(), request);
  if (path == "/api/evaluate" || request.method == "POST")
    return JsonError(405, path + ": " + (request.method == "POST" ? "GET only" : "POST only, with a JSON body"));
  if (path == "/") return {200, kHtml, RunsPage(asset_query)};
  if (path == "/run") return {200, kHtml, RunPage(asset_query, one_off != nullptr)};
  if (path == "/app.js") return {200, kScript, std::string(AppScript())};
  if (path == "/network.js") return {200, kScript, std::string(NetworkScript())};
  if (path == "/replay.js") return {200, kScript, std::string(ReplayScript())};
  if (path == "/try.js") return {200, kScript, std::string(TryScript())};
  if (path == "/style.css") return {200, "text/css; charset=utf-8", std::string(StyleSheet())};
  if (path == "/api/runs") return Json(RunsJson(view()));
  if (path == "/api/run") {
    const std::string id = QueryParam(request, "id");
    if (const auto run = RunJson(view(), id)) return Json(*run);
    return NotFound("no run " + id);
  }
  if (path == "/api/network") return NetworkAnswer(view(), request);
  if (path == "/api/replay") return ReplayAnswer(view(), request);
  return NotFound("no page " + path);
}

}  // namespace cgnp
