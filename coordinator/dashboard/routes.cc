#include "dashboard/routes.h"

#include "dashboard/pages.h"
#include "util/json_text.h"

namespace cgnp {
namespace {

constexpr char kHtml[] = "text/html; charset=utf-8";
constexpr char kJson[] = "application/json";

HttpResponse Json(const nlohmann::json& value) { return {200, kJson, JsonText(value, 0)}; }

HttpResponse NotFound(const std::string& what) { return {404, "text/plain; charset=utf-8", what + "\n"}; }

std::string Param(const HttpRequest& request, const std::string& key) {
  const auto it = request.query.find(key);
  return it == request.query.end() ? "" : it->second;
}

}  // namespace

HttpResponse AnswerDashboard(const HttpRequest& request, const std::function<DashboardView()>& view,
                             const std::string& token) {
  const std::string asset_query = token.empty() ? "" : "?token=" + token;
  const std::string& path = request.path;
  if (path == "/") return {200, kHtml, RunsPage(asset_query)};
  if (path == "/run") return {200, kHtml, RunPage(asset_query)};
  if (path == "/app.js") return {200, "text/javascript; charset=utf-8", std::string(AppScript())};
  if (path == "/style.css") return {200, "text/css; charset=utf-8", std::string(StyleSheet())};
  if (path == "/api/runs") return Json(RunsJson(view()));
  if (path == "/api/run") {
    const std::string id = Param(request, "id");
    if (const auto run = RunJson(view(), id)) return Json(*run);
    return NotFound("no run " + id);
  }
  return NotFound("no page " + path);
}

}  // namespace cgnp
