// Draws the chart_layout of a trace as SVG. Every string comes from a file
// that may have been edited by hand: it is escaped for XML (and control
// bytes shown as \xNN), and cut to the room it has, the whole text in a
// <title> (the browser's tooltip).

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <string_view>
#include <vector>

#include "chart_layout.hpp"
#include "morphcheck/organisms/text_escape.hpp"
#include "morphcheck/reports/trace_chart.hpp"

namespace morphcheck::reports {

namespace {

using detail::ChartEnd;
using detail::ChartLayout;
using detail::ChartMessage;
using detail::ChartRow;

// Sizes in px. A robot's lifeline is wider than a face's, which carries only
// arrows; a row grows with its messages and its state box.
constexpr double kGutter = 70;        // the loop bracket and step numbers
constexpr double kRobotColumn = 96;
constexpr double kFaceColumn = 62;
constexpr double kTop = 34;           // below the title
constexpr double kHeader = 40;
constexpr double kMessageHeight = 18;
constexpr double kStateHeight = 18;
constexpr double kEventWidth = 560;   // the column of the trace's words
constexpr double kStub = 50;          // an arrow from or to a robot the trace does not name
constexpr std::size_t kEventChars = 96;

std::string xml(std::string_view text) { return organisms::escape_xml(organisms::escape_text(text)); }

/// At most `chars` characters (UTF-8 sequences kept whole), "..." when cut.
std::string cut(std::string_view text, std::size_t chars) {
  const std::string s = organisms::escape_text(text);
  if (s.size() <= chars) return s;
  std::size_t n = chars > 3 ? chars - 3 : 0;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  return s.substr(0, n) + "...";
}

/// A text element holding `shown`, with the whole `full` as its tooltip.
std::string text_el(double x, double y, std::string_view cls, std::string_view anchor, std::string_view shown,
                    std::string_view full) {
  return fmt::format("<text class=\"{}\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"{}\"><title>{}</title>{}</text>\n", cls,
                     x, y, anchor, xml(full), xml(shown));
}

/// Lines of at most `chars` characters, broken at spaces (escaped first).
std::vector<std::string> wrap(std::string_view text, std::size_t chars) {
  std::vector<std::string> lines{""};
  std::string word;
  const std::string s = organisms::escape_text(text) + " ";
  for (const char c : s) {
    if (c != ' ') {
      word += c;
      continue;
    }
    if (!lines.back().empty() && lines.back().size() + 1 + word.size() > chars) lines.emplace_back();
    lines.back() += (lines.back().empty() ? "" : " ") + cut(word, chars);
    word.clear();
  }
  return lines;
}

class Drawing {
 public:
  Drawing(const ChartLayout& l, const std::vector<ChartNote>& notes) : l_(l), notes_(notes) {
    double x = kGutter + 12;
    for (const detail::Lifeline& line : l.lifelines) {
      const double w = line.robot < 0 ? kRobotColumn : kFaceColumn;
      x_.push_back(x + w / 2);
      width_.push_back(w);
      x += w;
    }
    right_ = x;
    double y = kTop + kHeader + 12;
    for (const ChartRow& row : l.rows) {
      top_.push_back(y);
      y += row_height(row);
    }
    bottom_ = y;
  }

  std::string svg() {
    const double width = right_ + 16 + kEventWidth;
    const double height = bottom_ + footer() + kHeader + 8;
    out_ = fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"message-sequence-chart\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
        "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\" font-size=\"11\">\n",
        width, height);
    out_ += "<style>.msc-step{fill:#555}.msc-label{font-size:10px}.msc-state{font-size:9.5px}"
            ".msc-event{fill:#333}.msc-fault-text{fill:#b71c1c;font-weight:bold}.msc-head{font-weight:bold}"
            ".msc-sub{font-size:9px;fill:#555}.msc-note{fill:#6a1b9a;font-weight:bold;font-size:10px}.msc-violation-text{fill:#b71c1c;font-weight:bold}</style>\n"
            "<defs><marker id=\"msc-arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" "
            "markerHeight=\"7\" orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"#1a237e\"/></marker></defs>\n"
            "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
    out_ += text_el(8, 20, "msc-head", "start", l_.title, l_.title);
    for (std::size_t i = 0; i < l_.rows.size(); ++i) {
      if (i % 2 == 1) band(top_[i], row_height(l_.rows[i]), "#f4f6f8");
    }
    lifelines();
    for (std::size_t i = 0; i < l_.rows.size(); ++i) row(i);
    loop();
    violation();
    for (const ChartNote& n : notes_) note(n);
    out_ += "</svg>\n";
    return std::move(out_);
  }

 private:
  // The violation's band and a gap before the lifelines' heads again.
  double footer() const { return violation_height() + 16; }

  static double row_height(const ChartRow& row) {
    const double messages = static_cast<double>(std::max<std::size_t>(1, row.messages.size()));
    return 8 + messages * kMessageHeight + (row.before != row.after ? kStateHeight : 0);
  }

  void band(double y, double h, std::string_view fill) {
    out_ += fmt::format("<rect x=\"0\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\"/>\n", y,
                        right_ + 16 + kEventWidth, h, fill);
  }

  void header(double y) {
    for (std::size_t i = 0; i < l_.lifelines.size(); ++i) {
      const detail::Lifeline& line = l_.lifelines[i];
      const bool face = line.robot >= 0;
      const double w = width_[i] - 8;
      out_ += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" rx=\"4\" fill=\"{}\" "
                          "stroke=\"#37474f\"/>\n",
                          x_[i] - w / 2, y, w, kHeader - 6, face ? "#eceff1" : "#e3f2fd");
      const std::string title = face ? "face " + line.title : line.title;
      out_ += text_el(x_[i], y + 14, "msc-head", "middle", cut(title, face ? 10 : 14), title);
      const std::string sub = face ? "of robot " + line.subtitle : line.subtitle;
      if (!sub.empty()) out_ += text_el(x_[i], y + 27, "msc-sub", "middle", cut(sub, face ? 11 : 19), sub);
    }
  }

  void lifelines() {
    for (std::size_t i = 0; i < l_.lifelines.size(); ++i) {
      const bool face = l_.lifelines[i].robot >= 0;
      out_ += fmt::format("<line class=\"lifeline\" data-name=\"{}\" x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" "
                          "y2=\"{:.1f}\" stroke=\"#607d8b\" stroke-width=\"{}\"{}/>\n",
                          xml(face ? l_.lifelines[static_cast<std::size_t>(l_.lifelines[i].robot)].title + "." +
                                         l_.lifelines[i].title
                                   : l_.lifelines[i].title),
                          x_[i], kTop + kHeader - 6, x_[i], bottom_ + footer(), face ? 1 : 1.6,
                          face ? " stroke-dasharray=\"4 3\"" : "");
    }
    header(kTop);
    header(bottom_ + footer());
  }

  double end_x(const ChartEnd& end, double other) const {
    if (end.lifeline >= 0) return x_[static_cast<std::size_t>(end.lifeline)];
    // A stub beside the named end, inside the lifelines' area.
    return other - kStub > kGutter ? other - kStub : other + kStub;
  }

  void message(const ChartMessage& m, double y) {
    const double named_from = m.from.lifeline >= 0 ? x_[static_cast<std::size_t>(m.from.lifeline)] : 0;
    const double named_to = m.to.lifeline >= 0 ? x_[static_cast<std::size_t>(m.to.lifeline)] : 0;
    const double x1 = end_x(m.from, named_to);
    const double x2 = end_x(m.to, named_from);
    std::string label = m.kind;
    if (m.from.lifeline < 0) label += " from " + m.from.unnamed;
    if (m.to.lifeline < 0) label += " to " + m.to.unnamed;
    out_ += fmt::format("<g class=\"message{}\" data-kind=\"{}\">", m.delivered ? "" : " lost", xml(m.kind));
    if (m.delivered) {
      out_ += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#1a237e\" "
                          "stroke-width=\"1.4\" marker-end=\"url(#msc-arrow)\"/>",
                          x1, y, x2, y);
    } else {
      // Lost: the arrow stops short of the receiver, crossed out.
      const double xm = x1 + 0.6 * (x2 - x1);
      out_ += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#c62828\" "
                          "stroke-width=\"1.4\" stroke-dasharray=\"5 3\"/>",
                          x1, y, xm, y);
      out_ += fmt::format("<g class=\"lost-mark\"><line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{3:.1f}\" "
                          "stroke=\"#c62828\" stroke-width=\"2.2\"/><line x1=\"{0:.1f}\" y1=\"{3:.1f}\" x2=\"{2:.1f}\" "
                          "y2=\"{1:.1f}\" stroke=\"#c62828\" stroke-width=\"2.2\"/></g>",
                          xm - 5, y - 5, xm + 5, y + 5);
      label += " (lost)";
    }
    if (m.from.lifeline < 0) out_ += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"#1a237e\"/>", x1, y);
    if (m.to.lifeline < 0) {
      out_ += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"#fff\" stroke=\"#1a237e\"/>", x2, y);
    }
    // A stub's label may run over its neighbours: it names who the trace does not.
    const double span = std::max(std::abs(x2 - x1), m.from.lifeline < 0 || m.to.lifeline < 0 ? 200.0 : 130.0);
    out_ += text_el((x1 + x2) / 2, y - 4, m.delivered ? "msc-label" : "msc-label msc-fault-text", "middle",
                    cut(label, static_cast<std::size_t>(span / 5.2)), label);
    out_ += "</g>\n";
  }

  void row(std::size_t i) {
    const ChartRow& r = l_.rows[i];
    const double y0 = top_[i];
    const bool faulty = !r.fault.empty();
    out_ += fmt::format("<g class=\"step\" data-step=\"{}\">\n", r.step);
    out_ += text_el(kGutter - 20, y0 + 8 + kMessageHeight / 2 + 4, faulty ? "msc-step msc-fault-text" : "msc-step", "end",
                    std::to_string(r.step), fmt::format("step {}", r.step));
    double y = y0 + 8 + kMessageHeight / 2 + 2;
    for (const detail::ChartInput& in : r.inputs) {
      if (in.lifeline < 0 || in.lifeline == r.actor) continue;
      out_ += fmt::format("<circle class=\"input\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"#fff\" stroke=\"#455a64\">"
                          "<title>{}</title></circle>\n",
                          x_[static_cast<std::size_t>(in.lifeline)], y, xml(in.text));
    }
    for (const ChartMessage& m : r.messages) {
      message(m, y);
      y += kMessageHeight;
    }
    if (r.messages.empty()) y += kMessageHeight;
    if (r.actor >= 0) {
      const double ax = x_[static_cast<std::size_t>(r.actor)];
      out_ += fmt::format("<circle class=\"actor\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3.5\" fill=\"#263238\"/>\n", ax,
                          y0 + 8 + kMessageHeight / 2 + 2);
      if (faulty) fault_mark(ax, y0 + 8 + kMessageHeight / 2 + 2, r.fault);
      if (r.before != r.after) state_box(ax, width_[static_cast<std::size_t>(r.actor)], y - 6, r);
    }
    const std::string words = faulty ? fmt::format("[fault: {}] {}", r.fault, r.event) : r.event;
    out_ += text_el(right_ + 16, y0 + 8 + kMessageHeight / 2 + 6, faulty ? "msc-event msc-fault-text" : "msc-event",
                    "start", cut(words, kEventChars), words);
    out_ += "</g>\n";
  }

  void note(const ChartNote& n) {
    if (n.step < 0 || static_cast<std::size_t>(n.step) >= top_.size()) return;
    const auto i = static_cast<std::size_t>(n.step);
    const double h = row_height(l_.rows[i]);
    out_ += fmt::format("<g class=\"note\" data-step=\"{}\"><rect x=\"4\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
                        "fill=\"none\" stroke=\"#6a1b9a\" stroke-width=\"2.5\" stroke-dasharray=\"6 3\"/>",
                        n.step, top_[i] + 1, right_ + 8 + kEventWidth, h - 2);
    out_ += text_el(right_ + 16, top_[i] + h - 4, "msc-note", "start", cut(n.words, kEventChars), n.words);
    out_ += "</g>\n";
  }

  void fault_mark(double x, double y, const std::string& fault) {
    // A red lightning bolt left of the lifeline.
    out_ += fmt::format("<path class=\"fault\" d=\"M{0:.1f},{1:.1f} l-6,7 h5 l-4,8 l10,-10 h-5 l4,-5 z\" fill=\"#c62828\">"
                        "<title>fault: {2}</title></path>\n",
                        x - 8, y - 9, xml(fault));
  }

  // As wide as its words, up to about two columns: only the actor has a
  // box in a row, so it may cover its neighbours' lifelines.
  void state_box(double x, double column, double y, const ChartRow& r) {
    const std::string after = r.becomes.empty() ? r.after : r.after + " = robot " + r.becomes;
    const double w = std::clamp(static_cast<double>(organisms::escape_text(after).size()) * 5.3 + 10, column - 8, 2.2 * kRobotColumn);
    out_ += fmt::format("<g class=\"state\"><rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"14\" rx=\"3\" "
                        "fill=\"#fff8e1\" stroke=\"#f9a825\"/>",
                        x - w / 2, y, w);
    out_ += text_el(x, y + 10.5, "msc-state", "middle", cut(after, static_cast<std::size_t>(w / 5.3)),
                    r.before + " -> " + after);
    out_ += "</g>\n";
  }

  void loop() {
    if (l_.loop_start < 0 || static_cast<std::size_t>(l_.loop_start) >= top_.size()) return;
    const double y1 = top_[static_cast<std::size_t>(l_.loop_start)] + 2;
    const double y2 = bottom_ - 2;
    const double x = 26;
    out_ += fmt::format("<g class=\"loop\"><path d=\"M{0:.1f},{1:.1f} h-8 V{2:.1f} h8\" fill=\"none\" stroke=\"#6a1b9a\" "
                        "stroke-width=\"2\" marker-start=\"url(#msc-arrow)\"/>",
                        x + 8, y1, y2);
    out_ += fmt::format("<text x=\"{0:.1f}\" y=\"{1:.1f}\" transform=\"rotate(-90 {0:.1f} {1:.1f})\" text-anchor=\"middle\" "
                        "fill=\"#6a1b9a\" font-size=\"10\">cycle: steps {2} to {3} repeat for ever</text></g>\n",
                        x - 8, (y1 + y2) / 2, l_.loop_start, l_.rows.back().step);
  }

  void violation() {
    const double y = bottom_ + 4;
    const std::string what = violation_words();
    if (l_.loop_start < 0) {
      if (!top_.empty()) {
        out_ += fmt::format("<rect class=\"violation-step\" x=\"2\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
                            "fill=\"none\" stroke=\"#c62828\" stroke-width=\"2\"/>\n",
                            top_.back(), right_ + 12 + kEventWidth, bottom_ - top_.back());
      }
    }
    const std::vector<std::string> lines = wrap("\u2717 " + what, violation_chars());
    out_ += fmt::format("<g class=\"violation\" data-property=\"{}\"><rect x=\"2\" y=\"{:.1f}\" width=\"{:.1f}\" "
                        "height=\"{:.1f}\" fill=\"#ffebee\" stroke=\"#c62828\"/>",
                        xml(l_.property), y, right_ + 12 + kEventWidth, violation_height());
    for (std::size_t k = 0; k < lines.size(); ++k) {
      out_ += text_el(10, y + 16 + 15 * static_cast<double>(k), "msc-violation-text", "start", lines[k], what);
    }
    out_ += "</g>\n";
  }

  std::size_t violation_chars() const { return static_cast<std::size_t>((right_ + kEventWidth) / 6.6); }
  std::string violation_words() const {
    if (l_.loop_start >= 0) return fmt::format("{} violated: {}", l_.property, l_.violation);
    if (l_.rows.empty()) return fmt::format("{} violated in the initial state: {}", l_.property, l_.violation);
    return fmt::format("{} violated at step {}: {}", l_.property, l_.rows.back().step, l_.violation);
  }
  double violation_height() const {
    return 10 + 15 * static_cast<double>(wrap("\u2717 " + violation_words(), violation_chars()).size());
  }

  const ChartLayout& l_;
  const std::vector<ChartNote>& notes_;
  std::vector<double> x_;
  std::vector<double> width_;
  std::vector<double> top_;
  double right_ = 0;
  double bottom_ = 0;
  std::string out_;
};

}  // namespace

std::string trace_chart_element(const Trace& trace, const std::vector<ChartNote>& notes) {
  return Drawing(detail::chart_layout(trace), notes).svg();
}

std::string trace_to_svg(const Trace& trace) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + trace_chart_element(trace);
}

}  // namespace morphcheck::reports
