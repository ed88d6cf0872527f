// A trace as text a person follows. Everything printed comes from a file
// that may have been edited by hand, so strings are escaped (no control
// byte reaches the terminal) and drawings are bounded (no crafted
// coordinate can make one huge).

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <map>

#include "morphcheck/reports/trace.hpp"

#include "morphcheck/organisms/text_escape.hpp"

namespace morphcheck::reports {

namespace {

// A connected organism of n robots spans at most n squares each way, plus
// one for the socket; none has more than organisms::kMaxRobots = 32 robots.
constexpr std::int64_t kMaxSpan = 2 * 32 + 3;
// Robot names are node names, a few characters long.
constexpr std::size_t kMaxLabel = 12;

/// Control bytes and bytes that are not UTF-8 as \xNN (ESC as \x1b).
std::string esc(std::string_view text) { return organisms::escape_text(text); }

}  // namespace

std::string draw_cells(const std::vector<TraceCell>& cells, bool socket) {
  if (cells.empty()) return {};
  // 64-bit bounds: a cell at x = 2^31 - 1 must not wrap the loop below.
  std::int64_t min_x = 0, max_x = 0, min_y = socket ? 1 : 0, max_y = socket ? 1 : 0;
  std::size_t width = 2;
  for (const TraceCell& c : cells) {
    min_x = std::min<std::int64_t>(min_x, c.x);
    max_x = std::max<std::int64_t>(max_x, c.x);
    min_y = std::min<std::int64_t>(min_y, c.y);
    max_y = std::max<std::int64_t>(max_y, c.y);
    width = std::max(width, esc(c.robot).size() + 1);
  }
  const std::int64_t span_x = max_x - min_x + 1;
  const std::int64_t span_y = max_y - min_y + 1;
  const std::int64_t most = std::min<std::int64_t>(kMaxSpan, static_cast<std::int64_t>(cells.size()) + 2);
  if (span_x > most || span_y > most) {
    return fmt::format("    (not drawn: the cells span {} x {} squares; {} robot{} cover at most {} x {})\n", span_x,
                       span_y, cells.size(), cells.size() == 1 ? "" : "s", most, most);
  }
  if (width > kMaxLabel + 1) {
    return fmt::format("    (not drawn: a robot name is longer than {} characters)\n", kMaxLabel);
  }
  std::map<std::pair<std::int64_t, std::int64_t>, std::string> at;
  for (const TraceCell& c : cells) {
    // A robot is drawn as its name followed by an arrow for its heading.
    const char* arrow = c.heading == "N" ? "^" : c.heading == "S" ? "v" : c.heading == "E" ? ">" : "<";
    at[{c.x, c.y}] = esc(c.robot) + arrow;
  }
  if (socket && !at.count({0, 1})) at[{0, 1}] = "##";
  std::string out;
  for (std::int64_t y = max_y; y >= min_y; --y) {
    std::string row = "    ";
    for (std::int64_t x = min_x; x <= max_x; ++x) {
      const auto it = at.find({x, y});
      const std::string cell = it == at.end() ? "." : it->second;
      row += fmt::format("{:>{}} ", cell, width);
    }
    while (!row.empty() && row.back() == ' ') row.pop_back();
    out += row + "\n";
  }
  return out;
}

std::string trace_to_text(const Trace& t) {
  std::string out;
  const TraceConfig& c = t.config;
  out += fmt::format("counterexample to {}: shape {} ({}), {} entry, variant {}, K = {}, faults {}{}\n", esc(c.property),
                     esc(c.shape), c.sequence.empty() ? "seed only" : esc(c.sequence), esc(c.strategy), esc(c.variant),
                     c.free_robots, esc(c.faults), c.mutation == "none" ? "" : ", mutant " + esc(c.mutation));
  out += fmt::format("{} step{}\n", t.steps.size(), t.steps.size() == 1 ? "" : "s");
  out += draw_cells(t.initial_cells, c.socket);
  for (const TraceStep& s : t.steps) {
    if (t.loop_start && s.index == *t.loop_start) out += "  -- the cycle starts here --\n";
    const std::string change = s.before == s.after ? esc(s.before) : esc(s.before) + " -> " + esc(s.after);
    out += fmt::format("{:>4}  {:<6} {}: {}\n", s.index, esc(s.robot), change, esc(s.event));
    for (const TraceMessage& m : s.messages) {
      out += fmt::format("{:>12}{} {} -> {}{}\n", "", esc(m.kind), m.sender.empty() ? "?" : esc(m.sender),
                         esc(m.receiver), m.delivered ? "" : "  (lost)");
    }
    if (s.cells) out += draw_cells(*s.cells, c.socket);
  }
  if (!t.violation.empty()) out += fmt::format("violation: {}\n", esc(t.violation));
  return out;
}

}  // namespace morphcheck::reports
