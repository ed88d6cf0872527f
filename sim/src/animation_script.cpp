// The player of the animation page. It validates nothing it does not need.
// The view frames the organism and the robots near it (robots are 8 cm in
// an 8 m arena: the whole arena is a box to tick); the page opens on the
// moment the data names (`focus_s`: a replay's divergence or failure), else
// on the last frame, and `#t=SECONDS` in the address opens any time
// (`#arena` shows the whole arena). Lit beacons are drawn in a layer above
// every robot, so a beacon on a face a robot has docked to stays visible.
#include "animation_script.hpp"

namespace morphcheck::sim::detail {

const char* const kAnimationScript = R"JS(
(function () {
  const data = JSON.parse(document.getElementById('run-data').textContent);
  const svgNS = 'http://www.w3.org/2000/svg';
  const svg = document.getElementById('arena');
  const half = data.arena_cm / 2;
  const whole = document.getElementById('whole-arena');
  const frames = data.frames;
  function el(name, attrs, parent) {
    const e = document.createElementNS(svgNS, name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  // The view: over the whole run, the bodies of the organism (the socket
  // and every body in a weld) and every body within NEAR cm of them, with a
  // margin, at least MIN cm across. Fixed for the page, so playing does not
  // make it jump.
  const NEAR = 30, MARGIN = 12, MIN = 60;
  function organismView() {
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    const add = function (f, i) {
      x0 = Math.min(x0, f.p[3 * i]); x1 = Math.max(x1, f.p[3 * i]);
      y0 = Math.min(y0, -f.p[3 * i + 1]); y1 = Math.max(y1, -f.p[3 * i + 1]);
    };
    for (const f of frames) {
      const core = {};
      data.bodies.forEach(function (b, i) { if (b.socket) core[i] = true; });
      for (let j = 0; j + 1 < f.j.length; j += 2) { core[f.j[j]] = true; core[f.j[j + 1]] = true; }
      const ids = Object.keys(core).map(Number);
      if (!ids.length) continue;
      let a0 = Infinity, b0 = Infinity, a1 = -Infinity, b1 = -Infinity;
      for (const i of ids) {
        a0 = Math.min(a0, f.p[3 * i]); a1 = Math.max(a1, f.p[3 * i]);
        b0 = Math.min(b0, -f.p[3 * i + 1]); b1 = Math.max(b1, -f.p[3 * i + 1]);
      }
      data.bodies.forEach(function (b, i) {
        const x = f.p[3 * i], y = -f.p[3 * i + 1];
        if (core[i] || (x > a0 - NEAR && x < a1 + NEAR && y > b0 - NEAR && y < b1 + NEAR)) add(f, i);
      });
    }
    if (x0 === Infinity && frames.length) {
      const f = frames[frames.length - 1];
      data.bodies.forEach(function (b, i) { add(f, i); });
    }
    if (x0 === Infinity) return null;
    const side = Math.max(0, ...data.bodies.map(function (b) { return b.side; }));
    const size = Math.max(MIN, x1 - x0 + 2 * MARGIN + side, y1 - y0 + 2 * MARGIN + side);
    const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    return [cx - size / 2, cy - size / 2, size, size];
  }
  const view = organismView();
  function frameView() {
    const box = whole.checked || !view ? [-half - 5, -half - 5, 2 * half + 10, 2 * half + 10] : view;
    svg.setAttribute('viewBox', box.join(' '));
  }
  el('rect', {x: -half, y: -half, width: 2 * half, height: 2 * half, fill: '#fafafa', stroke: '#333', 'stroke-width': 4}, svg);
  const world = el('g', {transform: 'scale(1 -1)'}, svg);
  const bodyLayer = el('g', {}, world), weldLayer = el('g', {}, world), beaconLayer = el('g', {}, world);
  const bodies = data.bodies.map(function (b) {
    const g = el('g', {}, bodyLayer);
    const h = b.side / 2;
    const rect = el('rect', {x: -h, y: -h, width: b.side, height: b.side, stroke: '#000', 'stroke-width': 0.3}, g);
    if (!b.socket) {
      el('line', {x1: h - 0.9, x2: h - 0.9, y1: -h * 0.7, y2: h * 0.7, stroke: '#fff', 'stroke-width': 1.4}, g);
    }
    const lights = [0, 1, 2, 3].map(function () {
      return el('circle', {r: 1.6, fill: '#ffeb3b', stroke: '#e65100', 'stroke-width': 0.5}, beaconLayer);
    });
    return {g: g, rect: rect, half: h, lights: lights};
  });
  const slider = document.getElementById('time');
  const label = document.getElementById('clock');
  slider.max = Math.max(0, frames.length - 1);
  const states = document.getElementById('legend-states');
  data.states.forEach(function (s, i) {
    const item = document.createElement('li');
    const swatch = document.createElement('b');
    swatch.style.color = data.colours[i];
    swatch.textContent = '\u25a0 ';
    item.appendChild(swatch);
    item.appendChild(document.createTextNode(s || '(none)'));
    states.appendChild(item);
  });
  function frameAt(t) {
    let k = 0;
    while (k + 1 < frames.length && frames[k + 1].t <= t + 1e-9) k++;
    return k;
  }
  // Marks: ticks on the timeline above the slider (the outcome's in its
  // own colour), a list to jump from, and the bodies of the latest mark
  // within 3 s outlined.
  const marks = data.marks || [];
  const timeline = document.getElementById('timeline');
  const markList = document.getElementById('mark-list');
  const ticks = document.getElementById('marks');
  const span = frames.length > 1 ? frames[frames.length - 1].t - frames[0].t : 1;
  function tick(t, cls, title) {
    const d = document.createElement('span');
    d.className = 'tick ' + cls;
    d.style.left = (frames.length ? Math.max(0, Math.min(100, 100 * (t - frames[0].t) / (span || 1))) : 0) + '%';
    d.title = title;
    d.addEventListener('click', function () { show(frameAt(t)); });
    timeline.appendChild(d);
  }
  marks.forEach(function (m) {
    const o = document.createElement('option');
    o.value = frameAt(m.t);
    ticks.appendChild(o);
    tick(m.t, m.loss ? 'loss' : 'step', m.t.toFixed(1) + ' s: ' + m.label);
    const li = document.createElement('li');
    const a = document.createElement('a');
    a.href = '#t=' + m.t.toFixed(1);
    a.textContent = m.t.toFixed(1) + ' s: ' + m.label;
    if (m.loss) a.className = 'loss';
    li.appendChild(a);
    markList.appendChild(li);
  });
  if (data.focus_s !== null && data.focus_s !== undefined) {
    tick(data.focus_s, 'focus', data.focus_label || 'the outcome');
    const f = document.getElementById('focus-link');
    if (f) f.href = '#t=' + data.focus_s.toFixed(1);
  }
  function draw(k) {
    const f = frames[k];
    if (!f) return;
    const lit = {};
    let loss = false;
    for (const m of marks) {
      if (m.t <= f.t && f.t - m.t <= 3) { m.bodies.forEach(function (b) { lit[b] = true; }); loss = loss || m.loss; }
    }
    bodies.forEach(function (b, i) {
      const x = f.p[3 * i], y = f.p[3 * i + 1], a = f.p[3 * i + 2];
      b.g.setAttribute('transform', 'translate(' + x + ' ' + y + ') rotate(' + a * 180 / Math.PI + ')');
      b.rect.setAttribute('fill', data.colours[f.s[i]]);
      b.rect.setAttribute('stroke', lit[i] ? (loss ? '#c62828' : '#ff6f00') : '#000');
      b.rect.setAttribute('stroke-width', lit[i] ? 1.5 : 0.3);
      b.lights.forEach(function (c, face) {
        const on = (f.b[i] >> face) & 1;
        c.style.display = on ? '' : 'none';
        if (!on) return;
        const fa = a + face * Math.PI / 2, r = b.half + 1.6;
        c.setAttribute('cx', x + r * Math.cos(fa));
        c.setAttribute('cy', y + r * Math.sin(fa));
      });
    });
    while (weldLayer.firstChild) weldLayer.removeChild(weldLayer.firstChild);
    for (let j = 0; j + 1 < f.j.length; j += 2) {
      const a = f.j[j], n = f.j[j + 1];
      el('line', {x1: f.p[3 * a], y1: f.p[3 * a + 1], x2: f.p[3 * n], y2: f.p[3 * n + 1], stroke: '#1a237e',
                  'stroke-width': 2.2, 'stroke-linecap': 'round'}, weldLayer);
    }
    const t = f.t, h = Math.floor(t / 3600), m = Math.floor(t / 60) % 60, s = (t % 60).toFixed(1);
    label.textContent = (h ? h + 'h ' : '') + m + 'm ' + s + 's (frame ' + (k + 1) + ' of ' + frames.length + ')';
    document.body.setAttribute('data-time', t.toFixed(1));
    document.body.setAttribute('data-frame', String(k));
  }
  function show(k) {
    slider.value = k;
    draw(k);
  }
  // '#t=5&arena': the time to open at, and the whole arena instead of the organism.
  function fromHash() {
    const words = location.hash.replace(/^#/, '').split('&');
    let t = null;
    for (const w of words) {
      if (w.startsWith('t=') && isFinite(parseFloat(w.slice(2)))) t = parseFloat(w.slice(2));
      if (w === 'arena') whole.checked = true;
    }
    return t;
  }
  function opening() {
    const t = fromHash();
    if (t !== null) return frameAt(t);
    // The focus: the first frame that shows it (at or after its time).
    if (data.focus_s !== null && data.focus_s !== undefined) {
      const k = frameAt(data.focus_s);
      return frames[k] && frames[k].t < data.focus_s - 1e-9 && k + 1 < frames.length ? k + 1 : k;
    }
    return Math.max(0, frames.length - 1);
  }
  let timer = null;
  const play = document.getElementById('play');
  function stop() { if (timer) { clearInterval(timer); timer = null; play.textContent = 'Play'; } }
  play.addEventListener('click', function () {
    if (timer) { stop(); return; }
    if (Number(slider.value) >= frames.length - 1) slider.value = 0;
    play.textContent = 'Pause';
    timer = setInterval(function () {
      const k = Number(slider.value) + 1;
      if (k >= frames.length) { stop(); return; }
      show(k);
    }, 50);
  });
  slider.addEventListener('input', function () { draw(Number(slider.value)); });
  whole.addEventListener('change', function () { frameView(); });
  window.addEventListener('hashchange', function () { stop(); show(opening()); frameView(); });
  document.getElementById('frame-count').textContent = String(frames.length);
  const first = opening();
  frameView();
  show(first);
  document.body.setAttribute('data-rendered', String(frames.length > 0 ? bodies.length : 0));
})();
)JS";

}  // namespace morphcheck::sim::detail
