#include "dashboard/pages.h"

namespace cgnp {
namespace {

// The pages' script (pages.h): fetches the JSON endpoints and draws them.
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

const kW = 640, kH = 320, kL = 64, kR = 12, kT = 12, kB = 36;

// The axes of a chart of generations g0..g1 against values lo..hi, with the hill-climbing
// rounds (past generation G) shaded; returns the scales.
function frame(el, g0, g1, lo, hi, gaGenerations) {
  el.replaceChildren();
  if (hi === lo) { hi += 0.5; lo -= 0.5; }
  const x = g => kL + (g - g0) / (g1 - g0) * (kW - kL - kR);
  const y = v => kT + (hi - v) / (hi - lo) * (kH - kT - kB);
  if (typeof gaGenerations === 'number' && gaGenerations < g1)
    svg(el, 'rect', {x: x(Math.max(gaGenerations, g0)), y: kT, width: x(g1) - x(Math.max(gaGenerations, g0)),
                     height: kH - kT - kB, class: 'hc'});
  svg(el, 'line', {x1: kL, y1: kH - kB, x2: kW - kR, y2: kH - kB, class: 'axis'});
  svg(el, 'line', {x1: kL, y1: kT, x2: kL, y2: kH - kB, class: 'axis'});
  for (let i = 0; i <= 4; ++i) {
    const v = lo + (hi - lo) * i / 4;
    svg(el, 'text', {x: kL - 6, y: y(v) + 4, 'text-anchor': 'end', class: 'tick'}, v.toPrecision(3));
    const g = Math.round(g0 + (g1 - g0) * i / 4);
    svg(el, 'text', {x: x(g), y: kH - kB + 16, 'text-anchor': 'middle', class: 'tick'}, String(g));
  }
  svg(el, 'text', {x: (kL + kW - kR) / 2, y: kH - 4, 'text-anchor': 'middle', class: 'tick'}, 'generation');
  return {x, y};
}

function nothingYet(el, text) {
  el.replaceChildren();
  svg(el, 'text', {x: kW / 2, y: kH / 2, 'text-anchor': 'middle', class: 'muted'}, text);
}

// The chart's extent as data attributes, for the browser test and for anyone reading the
// page: the generations drawn, their count and the highest value.
function describe(el, g0, g1, count, hi) {
  el.dataset.first = g0;
  el.dataset.last = g1;
  el.dataset.count = count;
  el.dataset.highest = hi;
}

// The fitness curves: max, mean and min per generation, the hill-climbing rounds shaded.
function drawCurve(el, curve, gaGenerations) {
  const keys = ['max', 'mean', 'min'];
  const values = curve.flatMap(p => keys.map(k => p[k]).filter(v => typeof v === 'number'));
  if (curve.length === 0 || values.length === 0) {
    nothingYet(el, 'no generations yet');
    describe(el, '', '', 0, '');
    return;
  }
  const g0 = curve[0].generation, g1 = Math.max(curve[curve.length - 1].generation, g0 + 1);
  const hi = Math.max(...values);
  const {x, y} = frame(el, g0, g1, Math.min(...values), hi, gaGenerations);
  for (const k of keys) {
    const points = curve.filter(p => typeof p[k] === 'number').map(p => x(p.generation) + ',' + y(p[k]));
    if (points.length > 0) svg(el, 'polyline', {points: points.join(' '), class: 'line ' + k, 'data-points': points.length});
  }
  describe(el, curve[0].generation, curve[curve.length - 1].generation, curve.length, hi);
}

// The seeds of one stage on one chart: each seed's max, thin, their mean and a band of one
// standard deviation about it (where two or more seeds reached the generation).
function drawSeeds(figure, overlay, gaGenerations) {
  figure.hidden = !overlay;
  if (!overlay) return;
  const el = figure.querySelector('svg');
  const spread = overlay.spread;
  const values = overlay.seeds.flatMap(s => s.curve.map(p => p[1]))
      .concat(spread.filter(r => r.sd !== null).flatMap(r => [r.mean - r.sd, r.mean + r.sd]));
  if (spread.length === 0) { nothingYet(el, 'no generations yet'); return; }
  const g0 = spread[0].generation, g1 = Math.max(spread[spread.length - 1].generation, g0 + 1);
  const {x, y} = frame(el, g0, g1, Math.min(...values), Math.max(...values), gaGenerations);
  const banded = spread.filter(r => r.sd !== null);
  if (banded.length > 0) {
    const upper = banded.map(r => x(r.generation) + ',' + y(r.mean + r.sd));
    const lower = banded.slice().reverse().map(r => x(r.generation) + ',' + y(r.mean - r.sd));
    svg(el, 'polygon', {points: upper.concat(lower).join(' '), class: 'band', 'data-points': banded.length});
  }
  overlay.seeds.forEach((s, i) => {
    const points = s.curve.map(p => x(p[0]) + ',' + y(p[1]));
    if (points.length > 0)
      svg(el, 'polyline', {points: points.join(' '), class: 'line seed seed' + (i % 6), 'data-id': s.id});
  });
  svg(el, 'polyline', {points: spread.map(r => x(r.generation) + ',' + y(r.mean)).join(' '), class: 'line seedmean'});
  el.dataset.seeds = overlay.seeds.length;
  describe(el, spread[0].generation, spread[spread.length - 1].generation, spread.length, Math.max(...values));
}

// Every worker on the domain; a gone one stays, marked, until its status is forgotten.
function renderWorkers(section, workers) {
  section.hidden = !workers;
  if (!workers) return;
  const tbody = section.querySelector('tbody');
  tbody.replaceChildren();
  for (const w of workers) {
    const tr = document.createElement('tr');
    tr.dataset.id = w.id;
    tr.className = w.alive ? 'alive' : 'gone';
    cell(tr, w.id);
    cell(tr, w.host);
    cell(tr, number(w.threads), 'num');
    cell(tr, number(w.capacity), 'num');
    cell(tr, number(w.in_hand), 'num');
    cell(tr, number(w.tasks_done), 'num');
    cell(tr, w.tasks_per_s.toFixed(1), 'num');
    cell(tr, w.alive ? 'yes' : 'no', 'alive ' + (w.alive ? 'yes' : 'no'));
    cell(tr, duration(w.last_seen_s) + ' ago', 'num');
    cell(tr, w.quarantined === null ? '?' : (w.quarantined ? 'yes' : 'no'));
    tbody.appendChild(tr);
  }
  section.dataset.alive = workers.filter(w => w.alive).length;
}

function renderRun(data) {
  renderFields(data.run);
  drawCurve(document.getElementById('curve'), data.curve, data.run.generations);
  drawSeeds(document.getElementById('seeds'), data.seeds, data.run.generations);
  renderWorkers(document.getElementById('workers'), data.workers);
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

}  // namespace

std::string_view AppScript() { return kScript; }

}  // namespace cgnp
