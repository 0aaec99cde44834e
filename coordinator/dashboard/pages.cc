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

constexpr std::string_view kRunBody = R"html(<body data-page="run">
<header><a id="back" href="/">&larr; runs</a><h1 id="title">run</h1><span id="status" class="muted"></span></header>
<main>
<dl id="fields"></dl>
<figure>
<svg id="curve" viewBox="0 0 640 320" role="img" aria-label="fitness per generation"></svg>
<figcaption><span class="key max">max</span> <span class="key mean">mean</span> <span class="key min">min</span>
<span class="key hc">hill climbing</span></figcaption>
</figure>
<p id="message" class="muted"></p>
</main>
<script src="/app.js__Q__"></script>
</body>
</html>
)html";

constexpr std::string_view kScript = R"js('use strict';
// The dashboard's pages: fetch the JSON endpoints every two seconds and redraw. Values go
// into the page as text nodes only, never as HTML, whatever a run's name holds.
const query = new URLSearchParams(location.search);
const token = query.get('token');
const kPollMs = 2000;

function withToken(path, params) {
  const url = new URL(path, location.href);
  for (const [k, v] of Object.entries(params || {})) url.searchParams.set(k, v);
  if (token) url.searchParams.set('token', token);
  return url.pathname + url.search;
}

async function getJson(path, params) {
  const response = await fetch(withToken(path, params), {cache: 'no-store'});
  if (!response.ok) throw new Error(path + ': ' + response.status + ' ' + (await response.text()));
  return response.json();
}

function number(v) {
  if (v === null || v === undefined) return '';
  if (typeof v !== 'number') return String(v);
  return Number.isInteger(v) ? String(v) : v.toPrecision(6);
}

function duration(s) {
  if (s === null || s === undefined) return '';
  s = Math.round(s);
  const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), r = s % 60;
  return (h ? h + 'h ' : '') + (h || m ? m + 'm ' : '') + r + 's';
}

// "g/G" in the GA, "G + r hc" once hill climbing has done r rounds.
function generation(run) {
  if (run.generation === null) return '';
  if (run.generations === null) return String(run.generation);
  if (run.generation > run.generations) return run.generations + ' + ' + (run.generation - run.generations) + ' hc';
  return run.generation + '/' + run.generations;
}

function cell(tr, content, cls) {
  const td = document.createElement('td');
  if (content instanceof Node) td.appendChild(content); else td.textContent = content;
  if (cls) td.className = cls;
  tr.appendChild(td);
}

function showStatus(text, error) {
  const el = document.getElementById('status');
  el.textContent = text;
  el.className = error ? 'error' : 'muted';
}

function renderRuns(data) {
  const tbody = document.querySelector('#runs tbody');
  tbody.replaceChildren();
  for (const run of data.runs) {
    const tr = document.createElement('tr');
    tr.dataset.id = run.id;
    const a = document.createElement('a');
    a.href = withToken('/run', {id: run.id});
    a.textContent = run.name;
    cell(tr, a);
    cell(tr, run.stage ?? '');
    cell(tr, run.phase ?? '');
    cell(tr, generation(run), 'num');
    cell(tr, number(run.best), 'num');
    cell(tr, number(run.evaluations), 'num');
    cell(tr, number(run.workers), 'num');
    cell(tr, duration(run.elapsed_s), 'num');
    cell(tr, duration(run.eta_s), 'num');
    cell(tr, run.status ?? '', 'status ' + (run.status ?? ''));
    tbody.appendChild(tr);
  }
  document.getElementById('empty').hidden = data.runs.length > 0;
}

const kFieldNames = [['stage', 'stage'], ['source', 'from'], ['status', 'status'], ['phase', 'phase'],
  ['generation', 'generation'], ['best', 'best'], ['evaluations', 'evaluations'], ['workers', 'workers'],
  ['elapsed_s', 'elapsed'], ['eta_s', 'ETA']];

function renderFields(run) {
  const dl = document.getElementById('fields');
  dl.replaceChildren();
  for (const [key, label] of kFieldNames) {
    const dt = document.createElement('dt');
    dt.textContent = label;
    const dd = document.createElement('dd');
    dd.id = 'field-' + key;
    dd.textContent = key === 'generation' ? generation(run)
        : key.endsWith('_s') ? duration(run[key]) : number(run[key]);
    dl.append(dt, dd);
  }
  document.getElementById('title').textContent = run.name;
  document.getElementById('message').textContent = run.message ?? '';
}

const svgNs = 'http://www.w3.org/2000/svg';
function svg(parent, name, attrs, text) {
  const el = document.createElementNS(svgNs, name);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  if (text !== undefined) el.textContent = text;
  parent.appendChild(el);
  return el;
}

// The fitness curves: max, mean and min per generation (a live run has no min), the
// hill-climbing rounds (past generation G) shaded.
function drawCurve(el, curve, gaGenerations) {
  el.replaceChildren();
  const W = 640, H = 320, L = 64, R = 12, T = 12, B = 36;
  const keys = ['max', 'mean', 'min'];
  const values = curve.flatMap(p => keys.map(k => p[k]).filter(v => typeof v === 'number'));
  if (curve.length === 0 || values.length === 0) {
    svg(el, 'text', {x: W / 2, y: H / 2, 'text-anchor': 'middle', class: 'muted'}, 'no generations yet');
    return;
  }
  const g0 = curve[0].generation, g1 = Math.max(curve[curve.length - 1].generation, g0 + 1);
  let lo = Math.min(...values), hi = Math.max(...values);
  if (hi === lo) { hi += 0.5; lo -= 0.5; }
  const x = g => L + (g - g0) / (g1 - g0) * (W - L - R);
  const y = v => T + (hi - v) / (hi - lo) * (H - T - B);
  if (typeof gaGenerations === 'number' && gaGenerations < g1)
    svg(el, 'rect', {x: x(Math.max(gaGenerations, g0)), y: T, width: x(g1) - x(Math.max(gaGenerations, g0)),
                     height: H - T - B, class: 'hc'});
  svg(el, 'line', {x1: L, y1: H - B, x2: W - R, y2: H - B, class: 'axis'});
  svg(el, 'line', {x1: L, y1: T, x2: L, y2: H - B, class: 'axis'});
  for (let i = 0; i <= 4; ++i) {
    const v = lo + (hi - lo) * i / 4;
    svg(el, 'text', {x: L - 6, y: y(v) + 4, 'text-anchor': 'end', class: 'tick'}, v.toPrecision(3));
    const g = Math.round(g0 + (g1 - g0) * i / 4);
    svg(el, 'text', {x: x(g), y: H - B + 16, 'text-anchor': 'middle', class: 'tick'}, String(g));
  }
  svg(el, 'text', {x: (L + W - R) / 2, y: H - 4, 'text-anchor': 'middle', class: 'tick'}, 'generation');
  for (const k of keys) {
    const points = curve.filter(p => typeof p[k] === 'number').map(p => x(p.generation) + ',' + y(p[k]));
    if (points.length > 0) svg(el, 'polyline', {points: points.join(' '), class: 'line ' + k, 'data-points': points.length});
  }
}

function renderRun(data) {
  renderFields(data.run);
  drawCurve(document.getElementById('curve'), data.curve, data.run.generations);
}

async function refresh(page) {
  try {
    if (page === 'runs') renderRuns(await getJson('/api/runs'));
    else renderRun(await getJson('/api/run', {id: query.get('id') ?? ''}));
    showStatus('updated ' + new Date().toLocaleTimeString(), false);
  } catch (e) {
    showStatus(String(e.message || e), true);
  }
  setTimeout(() => refresh(page), kPollMs);
}

const page = document.body.dataset.page;
if (page === 'run') document.getElementById('back').href = withToken('/', {});
refresh(page);
)js";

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
.key.hc::before { background: #f3ecd8; }
.key::before { content: ""; display: inline-block; width: 1.2em; height: 0.5em; margin-right: 0.3em; }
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
std::string RunPage(const std::string& asset_query) { return Fill(kRunBody, asset_query); }
std::string_view AppScript() { return kScript; }
std::string_view StyleSheet() { return kStyle; }

}  // namespace cgnp
