#ifndef CGNP_COORDINATOR_DASHBOARD_RUN_NETWORKS_H_
#define CGNP_COORDINATOR_DASHBOARD_RUN_NETWORKS_H_

#include "dashboard/http_server.h"
#include "dashboard/runs_json.h"

namespace cgnp {

// The networks of a run folder, drawn and replayed (routes.h):
//   GET /api/network?id=ID[&network=FILE]
//     {id, file, files (the network files the folder has), graph: NetworkGraph}
//   GET /api/replay?id=ID[&network=FILE][&shot=K][&seed=S]
//     {id, file, scenario_text (the resolved scenario replayed, text format: what
//      `cgnp-worker eval --scenario` takes to check it), ...Replay (replay.h)}
// FILE is a file name in the run's folder (best.textproto, ga_best.textproto,
// gen0_best.textproto, or any other network file put there; no folders), by default the
// first of those three the folder has. The scenario and seed are what the run trained on
// (summary.json's config_path and preset, LoadTrainingScenario), S overriding the seed; K
// is the shot or pursuit run, 0 by default.
// Errors are JSON {"error": "..."}: 404 for an unknown run or file, 400 for a malformed
// parameter or an index outside the scenario, 409 for what a run cannot answer (a live
// run, whose networks are in its coordinator's folder, not on the domain; a folder without
// a network yet; a run without summary.json, whose config is not known yet), 422 for a
// network or config file that does not load.
HttpResponse NetworkAnswer(const DashboardView& view, const HttpRequest& request);
HttpResponse ReplayAnswer(const DashboardView& view, const HttpRequest& request);

}  // namespace cgnp

#endif  // CGNP_COORDINATOR_DASHBOARD_RUN_NETWORKS_H_
