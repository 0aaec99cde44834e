#include "dashboard/pages.h"

namespace cgnp {
namespace {

// The run page's "Try a change" (pages.h): a form beside the network graph that edits one
// node at a time (its compare value, comparison, wheel speeds, branch, repeats and
// connections: what network_edits.h takes), keeps every change made, and posts them to
// /api/evaluate, which evaluates the edited network and the network as it is on the same
// shots; the two are shown side by side. A click on a node of the graph (not a nested
// network's: that opens it) chooses it. The page's ?edit=PATH chooses a node, &set.FIELD=V
// fills a field as if typed (set.connections=1,5 for connections), &try_shots=N and
// &try_seed=S the shots and seed, and &evaluate=1 submits the form. Uses app.js's helpers
// and network.js's graph (graphState, levelAt, showLevel).
constexpr std::string_view kScript = R"js('use strict';
const trial = {edits: new Map(), node: null, fromQuery: false};   // edits: path -> {field: value}
const kFieldLabels = {compare: 'compare value', comparison: 'comparison', speed_left: 'left wheel',
                      speed_right: 'right wheel', take: 'branch taken', repeats: 'repeats'};

// The level prefix of a node's path: "nodes[2].network.nodes[0]" -> "nodes[2].network.".
function levelOf(path) { const at = path.lastIndexOf('.network.'); return at < 0 ? '' : path.slice(0, at + 9); }

function nodeAt(path) {
  const level = graphState.graph && levelAt(graphState.graph, levelOf(path));
  return level ? level.nodes.find(n => n.path === path) || null : null;
}

function headLine(n) { return n.label.split('\n')[0]; }

// The node's value of `field` with the changes made so far.
function valueOf(n, field) {
  const edit = trial.edits.get(n.path);
  if (edit && field in edit) return edit[field];
  if (field === 'repeats') return n.repeats;
  if (field === 'connections') return n.connections.map(c => c.to);
  return n.values[field];
}

function original(n, field) {
  if (field === 'repeats') return n.repeats;
  if (field === 'connections') return n.connections.map(c => c.to);
  return n.values[field];
}

function setEdit(n, field, value) {
  const edit = Object.assign({}, trial.edits.get(n.path));
  if (JSON.stringify(value) === JSON.stringify(original(n, field))) delete edit[field]; else edit[field] = value;
  if (Object.keys(edit).length === 0) trial.edits.delete(n.path); else trial.edits.set(n.path, edit);
  showChanges();
}

function showChanges() {
  const parts = [];
  for (const [path, edit] of trial.edits)
    for (const [field, value] of Object.entries(edit))
      parts.push(path + ' ' + (kFieldLabels[field] || field) + ' \u2192 ' + (Array.isArray(value) ? value.join(', ') : value));
  const el = document.getElementById('try-changes');
  el.textContent = parts.length ? parts.length + ' change' + (parts.length > 1 ? 's' : '') + ': ' + parts.join('; ')
                                : 'No change yet: the edited network is the network as it is.';
  el.dataset.changes = parts.length;
}

function labelled(parent, text, input) {
  const label = document.createElement('label');
  label.append(text + ' ', input);
  parent.appendChild(label);
  return input;
}

function numberInput(n, field, attrs) {
  const input = document.createElement('input');
  input.type = 'number';
  input.id = 'try-f-' + field;
  Object.assign(input, attrs);
  input.value = String(valueOf(n, field));
  input.addEventListener('change', () => {
    const v = Number(input.value);
    if (input.value !== '' && Number.isFinite(v)) setEdit(n, field, v);
  });
  return input;
}

function choice(id, options, value, onChange) {
  const select = document.createElement('select');
  select.id = id;
  for (const [v, text] of options) {
    const o = document.createElement('option');
    o.value = String(v);
    o.textContent = text;
    select.appendChild(o);
  }
  select.value = String(value);
  select.addEventListener('change', () => onChange(select.value));
  return select;
}

// The inputs of the node chosen, each showing its value with the changes made so far.
function drawFields(n) {
  const box = document.getElementById('try-fields');
  box.replaceChildren();
  if (!n) return;
  const v = n.values;
  if ('compare' in v) {
    labelled(box, v.variable, choice('try-f-comparison', [['GREATER', '>'], ['LESS', '<']], valueOf(n, 'comparison'),
                                     x => setEdit(n, 'comparison', x)));
    labelled(box, 'compare', numberInput(n, 'compare', {step: 'any'}));
  }
  if ('speed_left' in v) {
    labelled(box, 'left wheel', numberInput(n, 'speed_left', {step: 'any', min: -1, max: 1}));
    if (v.movement === 'NORMAL') labelled(box, 'right wheel', numberInput(n, 'speed_right', {step: 'any', min: -1, max: 1}));
    else box.append(document.createTextNode('(' + v.movement + ': the right wheel follows the left)'));
  }
  if ('take' in v) labelled(box, 'branch taken', numberInput(n, 'take', {step: 1, min: 0}));
  labelled(box, 'repeats', numberInput(n, 'repeats', {step: 1, min: 1}));
  const level = levelAt(graphState.graph, levelOf(n.path));
  const targets = level.nodes.map((m, i) => [i, headLine(m)]);
  n.connections.forEach((c, k) => {
    labelled(box, (c.label || 'next') + ' \u2192', choice('try-f-connections-' + k, targets, valueOf(n, 'connections')[k], x => {
      const to = valueOf(n, 'connections').slice();
      to[k] = Number(x);
      setEdit(n, 'connections', to);
    }));
  });
}

// The node chooser lists the level the graph shows.
function fillChooser() {
  const select = document.getElementById('try-node');
  const level = graphState.graph && levelAt(graphState.graph, graphState.level);
  select.replaceChildren();
  if (!level) return;
  for (const n of level.nodes) {
    const o = document.createElement('option');
    o.value = n.path;
    o.textContent = headLine(n) + (trial.edits.has(n.path) ? ' (changed)' : '');
    select.appendChild(o);
  }
  if (!trial.node || levelOf(trial.node) !== graphState.level) trial.node = level.nodes.length ? level.nodes[0].path : null;
  select.value = trial.node ?? '';
  drawFields(nodeAt(trial.node ?? ''));
}

function chooseNode(path) {
  if (!nodeAt(path)) return false;
  if (levelOf(path) !== graphState.level) showLevel(levelOf(path));
  trial.node = path;
  fillChooser();
  return true;
}

// Called by network.js whenever it shows a level. Without --allow-eval (the body's
// data-eval) the form stays hidden: the dashboard would refuse what it sends.
function onLevelShown() {
  if (document.body.dataset.eval !== 'on') return;
  document.getElementById('try').hidden = false;
  fillChooser();
  if (!trial.fromQuery) { trial.fromQuery = true; applyQuery(); }
}

function resultRow(tbody, key, a, b) {
  const tr = document.createElement('tr');
  const td = (value, id, cls) => {
    const el = document.createElement('td');
    el.className = 'num' + (cls ? ' ' + cls : '');
    if (id) el.id = id;
    if (typeof value === 'number') el.dataset.value = String(value);
    el.textContent = number(value);
    tr.appendChild(el);
  };
  const th = document.createElement('th');
  th.textContent = key;
  tr.appendChild(th);
  td(a, 'try-original-' + key);
  td(b, 'try-edited-' + key);
  const change = typeof a === 'number' && typeof b === 'number' ? b - a : null;
  // Only the fitness has a better direction (up); a metric's change is shown uncoloured.
  td(change, '', key !== 'fitness' ? '' : change > 0 ? 'up' : change < 0 ? 'down' : '');
  tbody.appendChild(tr);
}

function showResult(d) {
  const table = document.getElementById('try-result');
  const tbody = table.querySelector('tbody');
  tbody.replaceChildren();
  resultRow(tbody, 'fitness', d.original.fitness, d.edited.fitness);
  const keys = [...new Set([...Object.keys(d.original.metrics), ...Object.keys(d.edited.metrics)])].sort();
  for (const key of keys) resultRow(tbody, key, d.original.metrics[key], d.edited.metrics[key]);
  table.hidden = false;
  table.dataset.seed = String(d.seed);
  table.dataset.shots = d.shots === null ? '' : String(d.shots);
  document.getElementById('try-message').textContent =
      d.scenario + (d.shots === null ? '' : ', ' + d.shots + ' shots') + ', seed ' + d.seed + ', ' + d.file +
      ' and its edit, evaluated ' + d.where + (d.config_unchanged ? '' : ' (the config changed since the run)');
  document.getElementById('try-download').href = 'data:text/plain;charset=utf-8,' + encodeURIComponent(d.edited_text);
  document.getElementById('try-download').hidden = false;
}

async function postJson(path, body) {
  const response = await fetch(withToken(path), {method: 'POST', cache: 'no-store',
      headers: {'Content-Type': 'application/json'}, body: JSON.stringify(body)});
  const text = await response.text();
  let data = null;
  try { data = JSON.parse(text); } catch (e) { data = null; }
  if (!response.ok) throw new Error(data && data.error ? data.error : response.status + ' ' + text);
  return data;
}

async function evaluateEdits() {
  const message = document.getElementById('try-message');
  const body = {id: query.get('id') ?? '', edits: [...trial.edits].map(([node, edit]) => Object.assign({node}, edit))};
  if (query.get('network')) body.network = query.get('network');
  const shots = document.getElementById('try-shots').value, seed = document.getElementById('try-seed').value.trim();
  if (shots) body.shots = Number(shots);
  if (seed) body.seed = seed;
  message.textContent = 'evaluating both networks\u2026';
  document.getElementById('try-result').hidden = true;
  try {
    showResult(await postJson('/api/evaluate', body));
  } catch (e) {
    message.textContent = 'Not evaluated: ' + String(e.message || e);
  }
}

// ?edit=PATH&set.FIELD=V...&try_shots=N&try_seed=S&evaluate=1: the form filled and sent as if by hand.
function applyQuery() {
  if (query.has('try_shots')) document.getElementById('try-shots').value = query.get('try_shots');
  if (query.has('try_seed')) document.getElementById('try-seed').value = query.get('try_seed');
  if (query.has('edit') && chooseNode(query.get('edit'))) {
    for (const [key, value] of query) {
      if (!key.startsWith('set.')) continue;
      const field = key.slice(4);
      const inputs = field === 'connections'
          ? value.split(',').map((v, k) => [document.getElementById('try-f-connections-' + k), v])
          : [[document.getElementById('try-f-' + field), value]];
      for (const [input, v] of inputs) {
        if (!input) continue;
        input.value = v;
        input.dispatchEvent(new Event('change'));
      }
    }
  }
  if (query.get('evaluate') === '1') document.getElementById('try-form').requestSubmit();
}

function startTry() {
  document.getElementById('try-form').addEventListener('submit', e => { e.preventDefault(); evaluateEdits(); });
  document.getElementById('try-node').addEventListener('change', e => chooseNode(e.target.value));
  document.getElementById('try-reset').addEventListener('click', () => {
    trial.edits.clear();
    showChanges();
    fillChooser();
  });
  showChanges();
}

if (document.body.dataset.page === 'run') startTry();
)js";

}  // namespace

std::string_view TryScript() { return kScript; }

}  // namespace cgnp
