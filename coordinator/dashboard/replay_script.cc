#include "dashboard/pages.h"

namespace cgnp {
namespace {

// The run page's replay (pages.h): /api/replay's frames animated on the field as SVG, with
// play, pause, step, a scrub slider and a speed; each frame's acting node highlighted in the
// network graph (network.js). The page's ?shot=K&seed=S load a replay at once, &play=1 plays
// it, &speed=X sets the speed. Uses app.js's helpers.
constexpr std::string_view kScript = R"js('use strict';
const kTickMs = 33;
const replay = {data: null, at: 0, playing: false, timer: null};

// World millimetres, y up, into the field's SVG (y down).
function fieldFrame(el, f) {
  el.replaceChildren();
  const m = 40, w = f.half_length + f.goal_depth + m, h = f.half_width + m;
  el.setAttribute('viewBox', `${-w} ${-h} ${2 * w} ${2 * h}`);
  const g = svg(el, 'g', {transform: 'scale(1,-1)'});
  svg(g, 'rect', {x: -f.half_length, y: -f.half_width, width: 2 * f.half_length, height: 2 * f.half_width,
                  class: 'pitch'});
  svg(g, 'line', {x1: 0, y1: -f.half_width, x2: 0, y2: f.half_width, class: 'markings'});
  for (const side of [-1, 1])
    svg(g, 'rect', {x: side < 0 ? -f.half_length - f.goal_depth : f.half_length, y: -f.goal_half_mouth,
                    width: f.goal_depth, height: 2 * f.goal_half_mouth, class: 'goal'});
  svg(g, 'line', {x1: f.keeper_line_x, y1: -f.keeper_line_half_length, x2: f.keeper_line_x,
                  y2: f.keeper_line_half_length, class: 'keeperline'});
  const parts = {
    robotTrail: svg(g, 'polyline', {class: 'trail robot', points: ''}),
    ballTrail: svg(g, 'polyline', {class: 'trail ball', points: ''}),
    robot: svg(g, 'g', {class: 'robot'}),
    ball: svg(g, 'circle', {r: f.ball_radius, class: 'ball'}),
  };
  const s = f.robot_half_size;
  svg(parts.robot, 'rect', {x: -s, y: -s, width: 2 * s, height: 2 * s});
  svg(parts.robot, 'line', {x1: 0, y1: 0, x2: 1.6 * s, y2: 0, class: 'heading'});
  return parts;
}

function showFrame(i) {
  const d = replay.data;
  if (!d) return;
  replay.at = Math.max(0, Math.min(i, d.frames.length - 1));
  const f = d.frames[replay.at];
  const p = replay.parts;
  const trail = (key) => d.frames.slice(0, replay.at + 1).map(fr => fr[key][0].toFixed(1) + ',' + fr[key][1].toFixed(1)).join(' ');
  p.robotTrail.setAttribute('points', trail('r'));
  p.ballTrail.setAttribute('points', trail('b'));
  p.robot.setAttribute('transform', `translate(${f.r[0]},${f.r[1]}) rotate(${f.r[2]})`);
  p.ball.setAttribute('cx', f.b[0]);
  p.ball.setAttribute('cy', f.b[1]);
  const last = replay.at === d.frames.length - 1;
  const el = document.getElementById('field');
  el.dataset.frame = replay.at;
  el.dataset.frames = d.frames.length;
  if (last) el.dataset.outcome = d.outcome; else delete el.dataset.outcome;
  document.getElementById('replay-scrub').value = replay.at;
  document.getElementById('replay-time').textContent =
      'step ' + (replay.at + 1) + ' of ' + d.frames.length + ' (' + ((replay.at + 1) * d.step_s).toFixed(2) + ' s)' +
      ' \u00b7 wheels ' + f.w[0].toFixed(2) + ', ' + f.w[1].toFixed(2) + ' \u00b7 acting: ' + (f.n ?? 'none');
  document.getElementById('replay-outcome').textContent = last
      ? d.unit.replace(/s$/, '') + ' ' + d.index + ': ' + d.outcome + (d.truncated ? ' (frames cut at the cap)' : '')
      : '';
  highlightNodes(f);
}

function pause() {
  replay.playing = false;
  clearTimeout(replay.timer);
  document.getElementById('replay-play').textContent = 'play';
}

function tick() {
  const speed = Number(document.getElementById('replay-speed').value) || 1;
  const frames = Math.max(1, Math.round(speed * kTickMs / (1000 * replay.data.step_s)));
  showFrame(replay.at + frames);
  if (replay.at >= replay.data.frames.length - 1) { pause(); return; }
  replay.timer = setTimeout(tick, kTickMs);
}

function play() {
  if (!replay.data) return;
  if (replay.playing) { pause(); return; }
  if (replay.at >= replay.data.frames.length - 1) showFrame(0);
  replay.playing = true;
  document.getElementById('replay-play').textContent = 'pause';
  replay.timer = setTimeout(tick, kTickMs);
}

async function loadReplay(autoplay) {
  pause();
  const message = document.getElementById('replay-message');
  const params = {id: query.get('id') ?? '', shot: document.getElementById('replay-index').value || '0'};
  const seed = document.getElementById('replay-seed').value;
  if (seed) params.seed = seed;
  if (query.get('network')) params.network = query.get('network');
  message.textContent = 'computing\u2026';
  try {
    const d = await getJson('/api/replay', params);
    replay.data = d;
    replay.parts = fieldFrame(document.getElementById('field'), d.field);
    const scrub = document.getElementById('replay-scrub');
    scrub.max = d.frames.length - 1;
    message.textContent = d.scenario + ', ' + d.unit.replace(/s$/, '') + ' ' + d.index + ' of ' + d.count +
        ', seed ' + d.seed + ', ' + d.file + (d.config_unchanged ? '' : ' (the config changed since the run)');
    document.getElementById('replay-controls').hidden = false;
    showFrame(0);
    if (autoplay) play();
  } catch (e) {
    message.textContent = 'No replay: ' + String(e.message || e);
  }
}

function startReplay() {
  const form = document.getElementById('replay-form');
  document.getElementById('replay-index').value = query.get('shot') ?? '0';
  document.getElementById('replay-seed').value = query.get('seed') ?? '';
  if (query.get('speed')) document.getElementById('replay-speed').value = query.get('speed');
  form.addEventListener('submit', e => { e.preventDefault(); loadReplay(false); });
  document.getElementById('replay-play').addEventListener('click', play);
  document.getElementById('replay-step').addEventListener('click', () => { pause(); showFrame(replay.at + 1); });
  document.getElementById('replay-back').addEventListener('click', () => { pause(); showFrame(replay.at - 1); });
  document.getElementById('replay-scrub').addEventListener('input', e => { pause(); showFrame(Number(e.target.value)); });
  if (query.has('shot')) loadReplay(query.get('play') === '1');
}

if (document.body.dataset.page === 'run') startReplay();
)js";

}  // namespace

std::string_view ReplayScript() { return kScript; }

}  // namespace cgnp
