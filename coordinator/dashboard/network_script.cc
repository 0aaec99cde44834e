#include "dashboard/pages.h"

namespace cgnp {
namespace {

// The run page's network graph (pages.h): /api/network's levels laid out as SVG, one level
// at a time; a click on a nested network's node opens its level, the path above it goes
// back. Uses app.js's helpers (withToken, getJson, svg, query).
constexpr std::string_view kScript = R"js('use strict';
const kBoxW = 190, kLineH = 14, kGapX = 36, kGapY = 46, kMaxChars = 30;
const graphState = {graph: null, level: query.get('graph') ?? '', highlight: null};

// The level a prefix names ("" the top, "nodes[2].network." the network inside node 2),
// null when there is none.
function levelAt(graph, prefix) {
  let level = graph, path = '';
  if (!prefix) return level;
  for (const part of prefix.slice(0, -'.network.'.length).split('.network.')) {
    path += part;
    const node = level.nodes.find(n => n.path === path);
    if (!node || !node.network) return null;
    level = node.network;
    path += '.network.';
  }
  return level;
}

function shortLine(line, chars) { return line.length > chars ? line.slice(0, chars - 1) + '\u2026' : line; }

// Ranks by breadth-first distance from the start node; nodes never reached come last.
function ranks(level) {
  const rank = level.nodes.map(() => -1);
  const todo = [level.start];
  rank[level.start] = 0;
  while (todo.length > 0) {
    const i = todo.shift();
    for (const c of level.nodes[i].connections)
      if (c.to >= 0 && c.to < rank.length && rank[c.to] < 0) { rank[c.to] = rank[i] + 1; todo.push(c.to); }
  }
  const last = Math.max(0, ...rank) + 1;
  return rank.map(r => r < 0 ? last : r);
}

function drawLevel(el, level, prefix) {
  el.replaceChildren();
  const defs = svg(el, 'defs', {});
  const marker = svg(defs, 'marker', {id: 'arrow', viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 7,
                                      markerHeight: 7, orient: 'auto-start-reverse'});
  svg(marker, 'path', {d: 'M0,0 L10,5 L0,10 z', class: 'arrowhead'});
  const rank = ranks(level);
  const rows = [];
  level.nodes.forEach((n, i) => { (rows[rank[i]] = rows[rank[i]] || []).push(i); });
  // A nested network's head line leaves room for its "open" mark.
  const lines = level.nodes.map(n => n.label.split('\n').map((l, k) => shortLine(l, k === 0 && n.network ? kMaxChars - 8 : kMaxChars)));
  const height = i => lines[i].length * kLineH + 12;
  const widest = Math.max(...rows.map(r => (r || []).length));
  const width = widest * (kBoxW + kGapX) + 2 * kGapX + 80;
  const pos = [];
  let y = 40;
  for (const row of rows) {
    if (!row) continue;
    const rowH = Math.max(...row.map(height));
    const x0 = (width - 80 - row.length * (kBoxW + kGapX) + kGapX) / 2;
    row.forEach((i, k) => { pos[i] = {x: x0 + k * (kBoxW + kGapX), y, h: height(i)}; });
    y += rowH + kGapY;
  }
  el.setAttribute('viewBox', '0 0 ' + width + ' ' + y);
  el.style.maxWidth = width + 'px';
  el.style.minWidth = Math.min(width, 560) + 'px';   // on a phone: readable, scrolled sideways
  const edges = svg(el, 'g', {class: 'edges'});
  const s = pos[level.start];
  if (s) {
    svg(edges, 'path', {d: `M${s.x + kBoxW / 2},${s.y - 30} L${s.x + kBoxW / 2},${s.y}`, class: 'edge start',
                        'marker-end': 'url(#arrow)'});
    svg(edges, 'text', {x: s.x + kBoxW / 2 + 6, y: s.y - 18, class: 'edgelabel'}, 'start');
  }
  let loop = 0;
  level.nodes.forEach((n, i) => {
    n.connections.forEach(c => {
      const a = pos[i], b = pos[c.to];
      if (!a || !b) return;
      let d, lx, ly;
      if (rank[c.to] > rank[i]) {
        const x1 = a.x + kBoxW / 2, y1 = a.y + a.h, x2 = b.x + kBoxW / 2, y2 = b.y, my = (y1 + y2) / 2;
        d = `M${x1},${y1} C${x1},${my} ${x2},${my} ${x2},${y2}`;
        lx = (x1 + x2) / 2; ly = my;
      } else {
        const out = 24 + 10 * (loop++ % 6);
        const x1 = a.x + kBoxW, y1 = a.y + a.h / 2, x2 = b.x + kBoxW, y2 = b.y + b.h / 2 + (i === c.to ? 10 : 0);
        const xr = Math.max(x1, x2) + out;
        d = `M${x1},${y1} C${xr},${y1} ${xr},${y2} ${x2},${y2}`;
        lx = xr - out / 4; ly = (y1 + y2) / 2;
      }
      svg(edges, 'path', {d, class: 'edge' + (n.reachable ? '' : ' unreached'), 'marker-end': 'url(#arrow)',
                          'data-from': i, 'data-to': c.to});
      if (c.label) svg(edges, 'text', {x: lx + 3, y: ly - 3, class: 'edgelabel'}, c.label);
    });
  });
  level.nodes.forEach((n, i) => {
    const p = pos[i];
    const g = svg(el, 'g', {class: ['node', n.kind, 'shade-' + n.shade, n.reachable ? '' : 'unreached',
                                    n.network ? 'nested' : ''].join(' ').trim(),
                            'data-path': n.path, 'data-index': i, transform: `translate(${p.x},${p.y})`});
    svg(g, 'title', {}, n.label + (n.network ? '\n(click to open its network)' : ''));
    svg(g, 'rect', {width: kBoxW, height: p.h, rx: n.kind === 'judgement' ? 14 : 4});
    lines[i].forEach((line, k) =>
      svg(g, 'text', {x: 8, y: 16 + k * kLineH, class: k === 0 ? 'head' : ''}, line));
    if (n.network) {
      svg(g, 'text', {x: kBoxW - 8, y: 16, 'text-anchor': 'end', class: 'open'}, '\u25b8 open');
      g.addEventListener('click', () => showLevel(n.path + '.network.'));
    } else if (typeof chooseNode === 'function') {   // try.js: the node to edit
      g.addEventListener('click', () => chooseNode(n.path));
    }
  });
  el.dataset.nodes = level.nodes.length;
  el.dataset.level = prefix;
}

// The path above the level shown: "network" > "nodes[2]" > ..., each a link back.
function drawCrumbs(prefix) {
  const nav = document.getElementById('network-crumbs');
  nav.replaceChildren();
  const parts = prefix ? prefix.slice(0, -'.network.'.length).split('.network.') : [];
  const link = (text, target) => {
    const a = document.createElement('a');
    a.href = '#network';
    a.textContent = text;
    a.addEventListener('click', e => { e.preventDefault(); showLevel(target); });
    nav.appendChild(a);
  };
  link(graphState.graph.name || 'network', '');
  let path = '';
  parts.forEach((part, k) => {
    path += part + '.network.';
    nav.appendChild(document.createTextNode(' \u203a '));
    if (k === parts.length - 1) nav.appendChild(document.createTextNode(part));
    else link(part, path);
  });
}

function showLevel(prefix) {
  const level = levelAt(graphState.graph, prefix);
  if (!level) return;
  graphState.level = prefix;
  drawLevel(document.getElementById('network'), level, prefix);
  drawCrumbs(prefix);
  highlightNodes(graphState.highlight);
  if (typeof onLevelShown === 'function') onLevelShown();   // try.js's form follows the level
}

// Marks the node that acted (or the nested network holding it) and the nodes that ran.
function highlightNodes(frame) {
  graphState.highlight = frame;
  const within = (path, node) => path === node || path.startsWith(node + '.');
  for (const g of document.querySelectorAll('#network g.node')) {
    const path = g.dataset.path;
    g.classList.toggle('acted', !!frame && !!frame.n && within(frame.n, path));
    g.classList.toggle('ran', !!frame && frame.ran.some(p => within(p, path)));
  }
}

// A run under way (a folder run, or a live run drawn from its folder's files) has gen0_best,
// then ga_best, then best: until it has its best (or any network, for a run before
// generation 0 ends) the graph is fetched again now and then.
const kNetworkPollMs = 10000;

async function loadNetwork() {
  const message = document.getElementById('network-message');
  const id = query.get('id') ?? '';
  const again = () => { if (!query.get('network')) setTimeout(loadNetwork, kNetworkPollMs); };
  try {
    const params = {id};
    if (query.get('network')) params.network = query.get('network');
    const data = await getJson('/api/network', params);
    graphState.graph = data.graph;
    document.getElementById('network-file').textContent = data.file + ': ' + data.graph.node_count + ' nodes';
    const el = document.getElementById('network');
    el.dataset.total = data.graph.node_count;
    message.textContent = '';
    showLevel(levelAt(data.graph, graphState.level) ? graphState.level : '');
    if (data.file !== 'best.textproto') again();
  } catch (e) {
    message.textContent = 'No network drawn: ' + String(e.message || e);
    again();
  }
}

if (document.body.dataset.page === 'run') loadNetwork();
)js";

}  // namespace

std::string_view NetworkScript() { return kScript; }

}  // namespace cgnp
