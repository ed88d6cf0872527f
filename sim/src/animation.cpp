// The page holds its data as one JSON object in a <script> element and draws
// it with a small script into an inline SVG: no library, no network, so it
// opens from a file anywhere (and in a headless browser in the tests).
#include "morphcheck/sim/animation.hpp"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <stdexcept>

namespace morphcheck::sim {
namespace {

/// A JSON string literal. '<' is escaped too, so that no state name can
/// close the <script> element the data sits in.
std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || c == '<') {
      out += fmt::format("\\u{:04x}", static_cast<unsigned>(u));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// Text for HTML content.
std::string html_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/// The frames as JSON: states are interned, poses in cm with 2 decimals.
std::string frames_json(const std::vector<WorldSnapshot>& frames, const std::vector<AnimationMark>& marks) {
  std::map<std::string, int> state_ids;
  std::vector<std::string> states;
  auto intern = [&](const std::string& s) {
    auto [it, inserted] = state_ids.emplace(s, static_cast<int>(states.size()));
    if (inserted) states.push_back(s);
    return it->second;
  };
  std::string body;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const WorldSnapshot& f = frames[k];
    std::string p, s, b, j;
    for (const BodySnapshot& x : f.bodies) {
      p += fmt::format("{}{:.2f},{:.2f},{:.4f}", p.empty() ? "" : ",", x.pose.x * 100, x.pose.y * 100, x.pose.heading);
      s += fmt::format("{}{}", s.empty() ? "" : ",", intern(x.state));
      b += fmt::format("{}{}", b.empty() ? "" : ",", static_cast<int>(x.beacons));
    }
    for (const DockedPair& d : f.joints) j += fmt::format("{}{},{}", j.empty() ? "" : ",", d.body, d.newcomer);
    body += fmt::format("{}{{\"t\":{:.1f},\"p\":[{}],\"s\":[{}],\"b\":[{}],\"j\":[{}]}}", k == 0 ? "" : ",\n", f.time_s, p,
                        s, b, j);
  }
  std::string names, colours;
  for (const std::string& st : states) {
    names += fmt::format("{}{}", names.empty() ? "" : ",", json_string(st));
    colours += fmt::format("{}{}", colours.empty() ? "" : ",", json_string(state_colour(st)));
  }
  std::string shapes;
  if (!frames.empty()) {
    for (const BodySnapshot& x : frames.front().bodies) {
      shapes += fmt::format("{}{{\"socket\":{},\"side\":{:.2f}}}", shapes.empty() ? "" : ",", x.socket ? "true" : "false",
                            x.side_m * 100);
    }
  }
  const double arena = frames.empty() ? 8.0 : frames.front().arena_side_m;
  // Optional in version 1: pages without marks have none.
  std::string mark_list;
  for (const AnimationMark& m : marks) {
    std::string ids;
    for (BodyId b : m.bodies) ids += fmt::format("{}{}", ids.empty() ? "" : ",", b);
    mark_list += fmt::format("{}{{\"t\":{:.1f},\"label\":{},\"bodies\":[{}],\"loss\":{}}}", mark_list.empty() ? "" : ",",
                             m.time_s, json_string(m.label), ids, m.loss ? "true" : "false");
  }
  return fmt::format(
      "{{\"format\":\"morphcheck-animation\",\"version\":1,\"arena_cm\":{:.1f},\"states\":[{}],\"colours\":[{}],"
      "\"bodies\":[{}],\"marks\":[{}],\"frames\":[\n{}]}}",
      arena * 100, names, colours, shapes, mark_list, body);
}

// The player. It validates nothing it does not need; it reports what it
// loaded in #frame-count and marks <body data-rendered> after the first draw.
constexpr const char* kScript = R"JS(
(function () {
  const data = JSON.parse(document.getElementById('run-data').textContent);
  const svgNS = 'http://www.w3.org/2000/svg';
  const svg = document.getElementById('arena');
  const half = data.arena_cm / 2;
  const zoom = document.getElementById('zoom');
  if (location.hash === '#zoom') zoom.checked = true;
  // The whole arena, or (zoom) the box around every body, 20 cm of margin,
  // at least 60 cm across: robots are 8 cm in an 8 m arena.
  function frame(f) {
    let x0 = -half - 5, y0 = -half - 5, x1 = half + 5, y1 = half + 5;
    if (zoom.checked && f.p.length) {
      x0 = Infinity; y0 = Infinity; x1 = -Infinity; y1 = -Infinity;
      for (let i = 0; i < f.p.length; i += 3) {
        x0 = Math.min(x0, f.p[i]); x1 = Math.max(x1, f.p[i]);
        y0 = Math.min(y0, -f.p[i + 1]); y1 = Math.max(y1, -f.p[i + 1]);
      }
      const size = Math.max(60, x1 - x0 + 40, y1 - y0 + 40), cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
      x0 = cx - size / 2; y0 = cy - size / 2; x1 = cx + size / 2; y1 = cy + size / 2;
    }
    svg.setAttribute('viewBox', x0 + ' ' + y0 + ' ' + (x1 - x0) + ' ' + (y1 - y0));
  }
  const floor = document.createElementNS(svgNS, 'rect');
  for (const [k, v] of [['x', -half], ['y', -half], ['width', 2 * half], ['height', 2 * half],
                        ['fill', '#fafafa'], ['stroke', '#333'], ['stroke-width', 4]]) floor.setAttribute(k, v);
  svg.appendChild(floor);
  const world = document.createElementNS(svgNS, 'g');
  world.setAttribute('transform', 'scale(1 -1)');
  svg.appendChild(world);
  const joints = document.createElementNS(svgNS, 'g');
  const bodies = data.bodies.map(function (b) {
    const g = document.createElementNS(svgNS, 'g');
    const r = document.createElementNS(svgNS, 'rect');
    const h = b.side / 2;
    for (const [k, v] of [['x', -h], ['y', -h], ['width', b.side], ['height', b.side],
                          ['stroke', '#000'], ['stroke-width', 0.3]]) r.setAttribute(k, v);
    g.appendChild(r);
    if (!b.socket) {
      const front = document.createElementNS(svgNS, 'line');
      for (const [k, v] of [['x1', h - 0.8], ['x2', h - 0.8], ['y1', -h * 0.6], ['y2', h * 0.6],
                            ['stroke', '#fff'], ['stroke-width', 1]]) front.setAttribute(k, v);
      g.appendChild(front);
    }
    const lights = [0, 1, 2, 3].map(function (f) {
      const c = document.createElementNS(svgNS, 'circle');
      const a = f * Math.PI / 2;
      for (const [k, v] of [['cx', (h + 1.2) * Math.cos(a)], ['cy', (h + 1.2) * Math.sin(a)], ['r', 1.2],
                            ['fill', '#ffeb3b'], ['stroke', '#f57f17'], ['stroke-width', 0.3]]) c.setAttribute(k, v);
      g.appendChild(c);
      return c;
    });
    world.appendChild(g);
    return {g: g, rect: r, lights: lights};
  });
  world.appendChild(joints);
  const slider = document.getElementById('time');
  const label = document.getElementById('clock');
  const legend = document.getElementById('legend');
  slider.max = Math.max(0, data.frames.length - 1);
  data.states.forEach(function (s, i) {
    const swatch = document.createElement('b');
    swatch.style.color = data.colours[i];
    swatch.textContent = '\u25a0 ';
    legend.appendChild(swatch);
    legend.appendChild(document.createTextNode((s || '(none)') + '  '));
  });
  // Marks (the replay's trace steps and lost messages): ticks on the
  // slider, a list to jump from, and the bodies of the latest mark within
  // 3 s highlighted.
  const marks = data.marks || [];
  const ticks = document.getElementById('marks');
  const markList = document.getElementById('mark-list');
  function frameAt(t) {
    let k = 0;
    while (k + 1 < data.frames.length && data.frames[k + 1].t <= t) k++;
    return k;
  }
  marks.forEach(function (m) {
    const o = document.createElement('option');
    o.value = frameAt(m.t);
    ticks.appendChild(o);
    const li = document.createElement('li');
    const a = document.createElement('a');
    a.href = '#';
    a.textContent = m.t.toFixed(1) + ' s: ' + m.label;
    if (m.loss) a.style.color = '#c62828';
    a.addEventListener('click', function (e) { e.preventDefault(); slider.value = frameAt(m.t); draw(Number(slider.value)); });
    li.appendChild(a);
    markList.appendChild(li);
  });
  function draw(k) {
    const f = data.frames[k];
    if (!f) return;
    frame(f);
    const lit = {};
    let loss = false;
    for (const m of marks) {
      if (m.t <= f.t && f.t - m.t <= 3) { m.bodies.forEach(function (b) { lit[b] = true; }); loss = loss || m.loss; }
    }
    bodies.forEach(function (b, i) {
      const x = f.p[3 * i], y = f.p[3 * i + 1], a = f.p[3 * i + 2] * 180 / Math.PI;
      b.g.setAttribute('transform', 'translate(' + x + ' ' + y + ') rotate(' + a + ')');
      b.rect.setAttribute('fill', data.colours[f.s[i]]);
      b.rect.setAttribute('stroke', lit[i] ? (loss ? '#c62828' : '#ff6f00') : '#000');
      b.rect.setAttribute('stroke-width', lit[i] ? 1.5 : 0.3);
      b.lights.forEach(function (c, face) { c.style.display = (f.b[i] >> face) & 1 ? '' : 'none'; });
    });
    while (joints.firstChild) joints.removeChild(joints.firstChild);
    for (let j = 0; j + 1 < f.j.length; j += 2) {
      const a = f.j[j], n = f.j[j + 1];
      const line = document.createElementNS(svgNS, 'line');
      for (const [k2, v] of [['x1', f.p[3 * a]], ['y1', f.p[3 * a + 1]], ['x2', f.p[3 * n]], ['y2', f.p[3 * n + 1]],
                             ['stroke', '#1a237e'], ['stroke-width', 1.5]]) line.setAttribute(k2, v);
      joints.appendChild(line);
    }
    const t = f.t, h = Math.floor(t / 3600), m = Math.floor(t / 60) % 60, s = (t % 60).toFixed(1);
    label.textContent = (h ? h + 'h ' : '') + m + 'm ' + s + 's (frame ' + (k + 1) + ' of ' + data.frames.length + ')';
  }
  let timer = null;
  document.getElementById('play').addEventListener('click', function () {
    if (timer) { clearInterval(timer); timer = null; this.textContent = 'Play'; return; }
    this.textContent = 'Pause';
    timer = setInterval(function () {
      const k = Number(slider.value) + 1;
      if (k >= data.frames.length) { clearInterval(timer); timer = null; return; }
      slider.value = k;
      draw(k);
    }, 50);
  });
  slider.addEventListener('input', function () { draw(Number(slider.value)); });
  zoom.addEventListener('change', function () { draw(Number(slider.value)); });
  document.getElementById('frame-count').textContent = String(data.frames.length);
  draw(0);
  document.body.setAttribute('data-rendered', String(data.frames.length > 0 ? bodies.length : 0));
})();
)JS";

}  // namespace

void AnimationRecorder::capture(const World& world) {
  if (every_ == 0 || world.steps() % every_ == 0) frames_.push_back(take_snapshot(world));
}

std::string AnimationRecorder::html(const std::string& title) const {
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += fmt::format("<title>{}</title>\n", html_text(title));
  page += "<style>body{font-family:sans-serif;margin:1em}#arena{width:min(90vw,85vh);height:min(90vw,85vh);"
          "border:1px solid #ccc}#time{width:min(90vw,85vh)}</style>\n</head>\n<body>\n";
  page += fmt::format("<h1>{}</h1>\n", html_text(title));
  page += "<p><button id=\"play\">Play</button> <span id=\"clock\"></span> &middot; "
          "<span id=\"frame-count\">0</span> frames &middot; "
          "<label><input id=\"zoom\" type=\"checkbox\"> zoom to the robots</label></p>\n"
          "<p><input id=\"time\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" list=\"marks\">"
          "<datalist id=\"marks\"></datalist></p>\n"
          "<svg id=\"arena\" xmlns=\"http://www.w3.org/2000/svg\"></svg>\n<p id=\"legend\"></p>\n"
          "<ol id=\"mark-list\"></ol>\n";
  page += "<script id=\"run-data\" type=\"application/json\">\n" + frames_json(frames_, marks_) + "\n</script>\n";
  page += "<script>" + std::string(kScript) + "</script>\n</body>\n</html>\n";
  return page;
}

void AnimationRecorder::write_html(const std::string& path, const std::string& title) const {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << html(title);
  if (!out) throw std::runtime_error("error writing " + path);
}

}  // namespace morphcheck::sim
