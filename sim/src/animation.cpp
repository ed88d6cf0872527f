// The page holds its data as one JSON object in a <script> element and draws
// it with a small script (animation_script.cpp) into an inline SVG: no
// library, no network, so it opens from a file anywhere (and in a headless
// browser in the tests). Above the picture: what the run came to (a
// replay's outcome), the controls, and beside the picture the legend, so
// that all of it shows without scrolling.
#include "morphcheck/sim/animation.hpp"

#include "animation_script.hpp"
#include "morphcheck/organisms/text_escape.hpp"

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
std::string html_text(const std::string& text) { return organisms::escape_xml(text); }

/// The frames as JSON: states are interned, poses in cm with 2 decimals.
std::string frames_json(const std::vector<WorldSnapshot>& frames, const std::vector<AnimationMark>& marks,
                        const AnimationSummary& summary) {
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
  // Optional in version 1 too: the moment the page opens on (null: the end).
  const std::string focus = summary.focus_s ? fmt::format("{:.1f}", *summary.focus_s) : "null";
  return fmt::format(
      "{{\"format\":\"morphcheck-animation\",\"version\":1,\"arena_cm\":{:.1f},\"states\":[{}],\"colours\":[{}],"
      "\"bodies\":[{}],\"marks\":[{}],\"focus_s\":{},\"focus_label\":{},\"frames\":[\n{}]}}",
      arena * 100, names, colours, shapes, mark_list, focus, json_string(summary.focus_label), body);
}

constexpr const char* kStyle =
    "body{font-family:sans-serif;margin:0.6em 1em}h1{font-size:1.2em;margin:0.2em 0}"
    "#summary{border-left:6px solid #777;padding:0.3em 0.8em;margin:0.4em 0;background:#f5f5f5}"
    "#summary.reproduced{border-color:#2e7d32}#summary.not-reproduced{border-color:#c62828}"
    "#summary h2{font-size:1.05em;margin:0.2em 0}#summary ul{margin:0.2em 0;padding-left:1.2em}"
    ".controls{margin:0.3em 0}#time,#timeline{width:min(62vw,74vh)}"
    "#timeline{position:relative;height:14px;background:#eee;border-radius:3px}"
    ".tick{position:absolute;top:0;width:3px;height:14px;margin-left:-1px;background:#ff6f00;cursor:pointer}"
    ".tick.loss{background:#c62828}.tick.focus{width:5px;margin-left:-2px;top:-4px;height:22px;background:#6a1b9a}"
    "#main{display:flex;gap:1em;align-items:flex-start}"
    "#arena{width:min(62vw,74vh);height:min(62vw,74vh);border:1px solid #ccc;flex:none}"
    "#side{font-size:0.85em;max-height:min(62vw,74vh);overflow:auto}#side ul{list-style:none;padding:0;margin:0.2em 0}"
    "#side h3{font-size:1em;margin:0.4em 0 0.1em}a.loss{color:#c62828}#chart{overflow:auto;max-width:100%}";

// The legend of everything but the states (which the script lists: the
// run's own), each with the mark the picture uses.
constexpr const char* kLegend =
    "<div id=\"legend\"><h3>Legend</h3><ul id=\"legend-marks\">"
    "<li><svg width=\"22\" height=\"14\"><rect x=\"3\" y=\"1\" width=\"12\" height=\"12\" fill=\"#9e9e9e\" "
    "stroke=\"#000\"/><line x1=\"13\" y1=\"3\" x2=\"13\" y2=\"11\" stroke=\"#fff\" stroke-width=\"2\"/></svg> "
    "a robot, coloured by its state; the white bar is its front face</li>"
    "<li><svg width=\"22\" height=\"14\"><circle cx=\"9\" cy=\"7\" r=\"4\" fill=\"#ffeb3b\" stroke=\"#e65100\"/>"
    "</svg> a lit beacon, outside the face it is on (drawn above every robot)</li>"
    "<li><svg width=\"22\" height=\"14\"><line x1=\"1\" y1=\"7\" x2=\"20\" y2=\"7\" stroke=\"#1a237e\" "
    "stroke-width=\"3\"/></svg> a weld: a docking lock closed between two bodies</li>"
    "<li><svg width=\"22\" height=\"14\"><rect x=\"3\" y=\"1\" width=\"12\" height=\"12\" fill=\"#212121\"/>"
    "</svg> the socket</li>"
    "<li><svg width=\"22\" height=\"14\"><rect x=\"3\" y=\"1\" width=\"12\" height=\"12\" fill=\"#fff\" "
    "stroke=\"#ff6f00\" stroke-width=\"2\"/></svg> the robots of a marked step (red: a message lost), for 3 s</li>"
    "</ul><h3>States</h3><ul id=\"legend-states\"></ul></div>";

/// What the run came to, above the picture.
std::string summary_html(const AnimationSummary& s) {
  if (s.outcome.empty() && s.facts.empty()) return {};
  std::string cls;
  for (char c : s.outcome) cls += c == ' ' ? '-' : c;
  std::string out = fmt::format("<div id=\"summary\" class=\"{}\"><h2 id=\"outcome\">{}</h2><ul>", html_text(cls),
                                html_text(s.outcome));
  for (const std::string& f : s.facts) out += "<li>" + html_text(f) + "</li>";
  out += "</ul>";
  if (s.focus_s) {
    out += fmt::format("<p>The page opens at {:.1f} s: <a id=\"focus-link\" href=\"#t={:.1f}\">{}</a> "
                       "(the purple tick).</p>",
                       *s.focus_s, *s.focus_s, html_text(s.focus_label));
  }
  return out + "</div>\n";
}

}  // namespace

void AnimationRecorder::capture(const World& world) {
  // Once per step at most: a caller may capture the first step twice.
  if (!frames_.empty() && frames_.back().time_s == world.time_s()) return;
  if (every_ == 0 || world.steps() % every_ == 0) frames_.push_back(take_snapshot(world));
}

std::string AnimationRecorder::html(const std::string& title) const {
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += fmt::format("<title>{}</title>\n<style>{}</style>\n</head>\n<body>\n", html_text(title), kStyle);
  page += fmt::format("<h1>{}</h1>\n", html_text(title));
  page += summary_html(summary_);
  page += "<p class=\"controls\"><button id=\"play\">Play</button> <span id=\"clock\"></span> &middot; "
          "<span id=\"frame-count\">0</span> frames" +
          (frames_.size() > 1 ? fmt::format(", one every {:.1f} s of simulated time", frames_[1].time_s - frames_[0].time_s)
                              : std::string()) +
          " &middot; <label><input id=\"whole-arena\" type=\"checkbox\"> the whole arena</label>"
          " &middot; <code>#t=SECONDS</code> in the address opens any time</p>\n"
          "<div id=\"timeline\"></div>\n"
          "<p><input id=\"time\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" list=\"marks\">"
          "<datalist id=\"marks\"></datalist></p>\n"
          "<div id=\"main\"><svg id=\"arena\" xmlns=\"http://www.w3.org/2000/svg\"></svg>\n<div id=\"side\">";
  page += kLegend;
  page += "<ol id=\"mark-list\"></ol></div></div>\n";
  if (!summary_.chart_svg.empty()) {
    page += "<h2 id=\"chart-heading\">The trace as a message sequence chart</h2>\n<div id=\"chart\">" +
            summary_.chart_svg + "</div>\n";
  }
  page += "<script id=\"run-data\" type=\"application/json\">\n" + frames_json(frames_, marks_, summary_) +
          "\n</script>\n";
  page += "<script>" + std::string(detail::kAnimationScript) + "</script>\n</body>\n</html>\n";
  return page;
}

void AnimationRecorder::write_html(const std::string& path, const std::string& title) const {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << html(title);
  if (!out) throw std::runtime_error("error writing " + path);
}

}  // namespace morphcheck::sim
