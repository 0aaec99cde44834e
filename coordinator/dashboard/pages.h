#ifndef CGNP_COORDINATOR_DASHBOARD_PAGES_H_
#define CGNP_COORDINATOR_DASHBOARD_PAGES_H_

#include <string>
#include <string_view>

namespace cgnp {

// The dashboard's pages, compiled into the binary: nothing is loaded from elsewhere, at run
// time or ever (no CDN; vanilla JavaScript, charts as inline SVG). The pages are shells that
// app.js fills from the JSON endpoints and keeps up to date by polling them.

// The runs page (/) and a run's page (/run?id=ID). `asset_query` is appended to the URLs of
// app.js and style.css: "?token=T" when the dashboard has a token, so that they load too.
// `allow_eval` (--allow-eval) shows the run page's "Try a change" form, which is hidden
// otherwise: its POST would only answer 403.
std::string RunsPage(const std::string& asset_query);
std::string RunPage(const std::string& asset_query, bool allow_eval);

std::string_view AppScript();       // /app.js (app_script.cc)
std::string_view NetworkScript();   // /network.js: the run page's network graph (network_script.cc)
std::string_view ReplayScript();    // /replay.js: the run page's replay (replay_script.cc)
std::string_view TryScript();       // /try.js: the run page's "Try a change" (try_script.cc)
std::string_view StyleSheet();   // /style.css

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_PAGES_H_
