#include "dashboard/pages.h"

namespace cgnp {
namespace {

// Both pages: the head, then the body named by data-page, which app.js reads to know what
// to draw. __Q__ is where the asset query goes.
constexpr std::string_view kHead = R"html(<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>CGNP dashboard</title>
<link rel="stylesheet" href="/style.css__Q__">
</head>
)html";

constexpr std::string_view kRunsBody = R"html(<body data-page="runs">
<header><h1>CGNP runs</h1><span id="status" class="muted"></span></header>
<main>
<div class="scroll">
<table id="runs">
<thead><tr><th>name</th><th>stage</th><th>phase</th><th>generation</th><th>best</th><th>evaluations</th>
<th>workers</th><th>elapsed</th><th>ETA</th><th>status</th></tr></thead>
<tbody></tbody>
</table>
</div>
<p id="empty" class="muted" hidden>No runs: none in the --runs folder, none on the DDS domain yet.</p>
</main>
<script src="/app.js__Q__"></script>
</body>
</html>
)html";

// data-eval: "on" when POST /api/evaluate is allowed (--allow-eval); try.js shows its form then only.
constexpr std::string_view kRunBody = R"html(<body data-page="run" data-eval="__EVAL__">
<header><a id="back" href="/">&larr; runs</a><h1 id="title">run</h1><span id="status" class="muted"></span></header>
<main>
<dl id="fields"></dl>
<figure>
<svg id="curve" viewBox="0 0 640 320" role="img" aria-label="fitness per generation"></svg>
<figcaption><span class="key max">max</span> <span class="key mean">mean</span> <span class="key min">min</span>
<span class="key hc">hill climbing</span></figcaption>
</figure>
<figure id="seeds" hidden>
<svg viewBox="0 0 640 320" role="img" aria-label="best fitness per generation of every seed"></svg>
<figcaption><span class="key seedmean">mean of the seeds</span> <span class="key band">&plusmn; one sd</span>
<span class="key seed0">each seed's max</span></figcaption>
</figure>
<p id="message" class="muted"></p>
<section id="workers" hidden>
<h2>Workers</h2>
<div class="scroll">
<table>
<thead><tr><th>worker</th><th>host</th><th>threads</th><th>capacity</th><th>in hand</th><th>tasks done</th>
<th>tasks/s</th><th>alive</th><th>last seen</th><th>quarantined</th></tr></thead>
<tbody></tbody>
</table>
</div>
<p class="muted">Quarantine is the coordinator's own judgement and on no topic: "?" here (its log says
which workers it quarantined).</p>
</section>
<section id="network-section">
<h2>Best network <span id="network-file" class="muted"></span></h2>
<nav id="network-crumbs"></nav>
<div class="beside">
<div class="graph-column">
<div class="scroll graph"><svg id="network" role="img" aria-label="the run's best network"></svg></div>
<p class="muted"><span class="key judgement">judgement</span> <span class="key wheels">wheels</span>
<span class="key fuzzy">fuzzy engine</span> <span class="key network">nested network (click to open)</span>
<span class="key acted">acting in the replay</span></p>
<p id="network-message" class="muted"></p>
</div>
<aside id="try" hidden>
<h3>Try a change</h3>
<form id="try-form">
<label>node <select id="try-node"></select></label>
<div id="try-fields"></div>
<label>shots <input id="try-shots" type="number" min="1" max="1000" placeholder="the training's"></label>
<label>seed <input id="try-seed" inputmode="numeric" placeholder="the training's"></label>
<div><button type="submit" id="try-evaluate">Evaluate</button>
<button type="button" id="try-reset">undo changes</button></div>
</form>
<p id="try-changes" class="muted"></p>
<p id="try-message" class="muted"></p>
<div class="scroll"><table id="try-result" hidden>
<thead><tr><th></th><th>original</th><th>edited</th><th>change</th></tr></thead><tbody></tbody>
</table></div>
<p><a id="try-download" download="edited.textproto" hidden>the edited network (a network file)</a></p>
<p class="muted">A click on a node chooses it. Both networks play the same shots (the training's scenario
and seed unless set here), evaluated in-process on the dashboard's host, not on the DDS workers, so DDS
Security's permissions play no part; off unless the dashboard runs with <code>--allow-eval</code>.</p>
</aside>
</div>
</section>
<section id="replay-section">
<h2>Replay</h2>
<form id="replay-form"><label>shot or run <input id="replay-index" type="number" min="0" value="0"></label>
<label>seed <input id="replay-seed" inputmode="numeric" placeholder="the training's"></label>
<button type="submit" id="replay-load">replay</button></form>
<p id="replay-message" class="muted"></p>
<figure class="field"><svg id="field" viewBox="-1290 -940 2580 1880" role="img" aria-label="the replay on the field"></svg>
<figcaption id="replay-outcome"></figcaption></figure>
<div id="replay-controls" hidden>
<button type="button" id="replay-back">&lsaquo; step</button>
<button type="button" id="replay-play">play</button>
<button type="button" id="replay-step">step &rsaquo;</button>
<input id="replay-scrub" type="range" min="0" max="0" value="0" aria-label="frame">
<label>speed <select id="replay-speed"><option>0.25</option><option>0.5</option><option selected>1</option>
<option>2</option><option>4</option><option>8</option><option>16</option></select></label>
<div id="replay-time" class="muted"></div>
</div>
</section>
</main>
<script src="/app.js__Q__"></script>
<script src="/network.js__Q__"></script>
<script src="/replay.js__Q__"></script>
<script src="/try.js__Q__"></script>
</body>
</html>
)html";


constexpr std::string_view kStyle = R"css(
:root { font-family: system-ui, sans-serif; color: #1d2433; background: #fafbfc; }
body { margin: 0; }
header { display: flex; flex-wrap: wrap; align-items: baseline; gap: 1rem; padding: 0.6rem 1rem;
         background: #1d2433; color: #fff; }
header h1 { font-size: 1.2rem; margin: 0; }
header a { color: #9cc3ff; }
main { padding: 0.8rem 1rem; }
.scroll { overflow-x: auto; }
table { border-collapse: collapse; width: 100%; font-size: 0.9rem; }
th, td { padding: 0.3rem 0.5rem; border-bottom: 1px solid #dde1e8; text-align: left; white-space: nowrap; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.muted { color: #6b7485; }
header .muted { color: #b8c0cc; }
.error { color: #ffb3b3; }
.status.running { color: #1f7a36; font-weight: 600; }
.status.lost, .status.failed, .status.unreadable { color: #b3261e; font-weight: 600; }
dl { display: grid; grid-template-columns: max-content 1fr; gap: 0.2rem 1rem; margin: 0 0 1rem; }
dt { color: #6b7485; }
dd { margin: 0; font-variant-numeric: tabular-nums; }
figure { margin: 0; max-width: 960px; }
svg { width: 100%; height: auto; background: #fff; border: 1px solid #dde1e8; }
svg .axis { stroke: #6b7485; }
svg .tick { font-size: 11px; fill: #6b7485; }
svg .line { fill: none; stroke-width: 2; }
svg .max, .key.max::before { stroke: #1f5fbf; background: #1f5fbf; }
svg .mean, .key.mean::before { stroke: #2e9e55; background: #2e9e55; }
svg .min, .key.min::before { stroke: #c2571a; background: #c2571a; }
svg .hc { fill: #f3ecd8; }
svg .band, .key.band::before { fill: #1f5fbf33; background: #1f5fbf33; }
svg .seed { stroke-width: 1; opacity: 0.8; }
svg .seedmean, .key.seedmean::before { stroke: #1d2433; background: #1d2433; }
svg .seed0, .key.seed0::before { stroke: #1f5fbf; background: #1f5fbf; }
svg .seed1 { stroke: #2e9e55; } svg .seed2 { stroke: #c2571a; } svg .seed3 { stroke: #8a3fb5; }
svg .seed4 { stroke: #b3261e; } svg .seed5 { stroke: #6b7485; }
h2 { font-size: 1rem; margin: 1.2rem 0 0.4rem; }
tr.gone td { color: #6b7485; }
td.alive.no { color: #b3261e; font-weight: 600; }
.key.hc::before { background: #f3ecd8; }
.key::before { content: ""; display: inline-block; width: 1.2em; height: 0.5em; margin-right: 0.3em; }
#network-crumbs { margin: 0 0 0.4rem; font-size: 0.9rem; }
svg .node rect { stroke: #333; stroke-width: 1; }
svg .node text { font-size: 11px; fill: #1d2433; }
svg .node text.head { font-weight: 600; }
svg .node text.open { fill: #5a4a8a; }
svg .node.nested { cursor: pointer; }
svg .shade-judgement rect, .key.judgement::before { fill: #fff4c2; background: #fff4c2; }
svg .shade-wheels rect, .key.wheels::before { fill: #d6e6ff; background: #d6e6ff; }
svg .shade-fuzzy rect, .key.fuzzy::before { fill: #d9f2d9; background: #d9f2d9; }
svg .shade-network rect, .key.network::before { fill: #e8e0f5; background: #e8e0f5; }
svg .node.unreached rect { fill: #f0f0f0; stroke: #9a9a9a; stroke-dasharray: 4 3; }
svg .node.unreached text { fill: #808080; }
svg .node.ran rect { stroke: #c2571a; stroke-width: 2; }
svg .node.acted rect, .key.acted::before { stroke: #b3261e; stroke-width: 4; background: #b3261e; }
svg .edge { fill: none; stroke: #333; stroke-width: 1.2; }
svg .edge.unreached { stroke: #9a9a9a; stroke-dasharray: 4 3; }
svg .arrowhead { fill: #333; }
svg .edgelabel { font-size: 10px; fill: #1d2433; paint-order: stroke; stroke: #fff; stroke-width: 3px; }
.beside { display: grid; grid-template-columns: minmax(0, 1fr) minmax(18rem, 27rem); gap: 1rem; align-items: start; }
.graph-column { min-width: 0; }
#try { border: 1px solid #dde1e8; background: #fff; padding: 0.5rem 0.8rem; font-size: 0.9rem; }
#try h3 { font-size: 0.95rem; margin: 0.2rem 0 0.5rem; }
#try-form, #try-fields { display: flex; flex-direction: column; gap: 0.4rem; }
#try-form label { display: flex; justify-content: space-between; gap: 0.5rem; align-items: center; }
#try-form input, #try-form select { width: 11rem; max-width: 60%; }
#try-result td.up { color: #1f7a36; } #try-result td.down { color: #b3261e; }
#try-result th, #try-result td { padding: 0.2rem 0.3rem; font-size: 0.8rem; }
#try-result tbody th { font-weight: normal; color: #6b7485; white-space: normal; overflow-wrap: anywhere; }
svg .node { cursor: pointer; }
#replay-form { display: flex; flex-wrap: wrap; gap: 0.6rem; align-items: center; margin-bottom: 0.4rem; }
#replay-form input { width: 7rem; }
#replay-controls { display: flex; flex-wrap: wrap; gap: 0.5rem; align-items: center; margin-top: 0.4rem; max-width: 960px; }
#replay-scrub { flex: 1 1 12rem; }
#replay-time { flex-basis: 100%; font-variant-numeric: tabular-nums; }
figure.field svg { background: #2f7d3a; }
svg .pitch { fill: #3b8f47; stroke: #fff; stroke-width: 6; }
svg .markings { stroke: #fff; stroke-width: 4; }
svg .goal { fill: #e6e6e6; stroke: #fff; stroke-width: 4; }
svg .keeperline { stroke: #ffd54a; stroke-width: 6; stroke-dasharray: 20 12; }
svg .trail { fill: none; stroke-width: 5; opacity: 0.7; }
svg .trail.robot { stroke: #9cc3ff; } svg .trail.ball { stroke: #ffb74d; }
svg .robot rect { fill: #1f5fbf; stroke: #fff; stroke-width: 4; }
svg .robot .heading { stroke: #fff; stroke-width: 8; }
svg circle.ball { fill: #ff8f00; stroke: #fff; stroke-width: 3; }
#replay-outcome { font-weight: 600; min-height: 1.2em; }
@media (max-width: 900px) { .beside { grid-template-columns: minmax(0, 1fr); } }
@media (max-width: 600px) { th, td { padding: 0.25rem 0.3rem; font-size: 0.8rem; } }
)css";

std::string Fill(std::string_view body, const std::string& asset_query) {
  std::string page = std::string(kHead) + std::string(body);
  for (std::size_t at = page.find("__Q__"); at != std::string::npos;
       at = page.find("__Q__", at + asset_query.size()))
    page.replace(at, 5, asset_query);
  return page;
}

}  // namespace

std::string RunsPage(const std::string& asset_query) { return Fill(kRunsBody, asset_query); }
std::string RunPage(const std::string& asset_query, bool allow_eval) {
  std::string page = Fill(kRunBody, asset_query);
  const std::string mark = "__EVAL__";
  page.replace(page.find(mark), mark.size(), allow_eval ? "on" : "off");
  return page;
}
std::string_view StyleSheet() { return kStyle; }

}  // namespace cgnp
