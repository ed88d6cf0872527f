#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "morphcheck/reports/trace.hpp"

namespace morphcheck::reports {

std::string draw_cells(const std::vector<TraceCell>& cells, bool socket) {
  if (cells.empty()) return {};
  int min_x = 0, max_x = 0, min_y = socket ? 1 : 0, max_y = socket ? 1 : 0;
  std::size_t width = 2;
  std::map<std::pair<int, int>, std::string> at;
  for (const TraceCell& c : cells) {
    min_x = std::min(min_x, c.x);
    max_x = std::max(max_x, c.x);
    min_y = std::min(min_y, c.y);
    max_y = std::max(max_y, c.y);
    // A robot is drawn as its name followed by an arrow for its heading.
    const char* arrow = c.heading == "N" ? "^" : c.heading == "S" ? "v" : c.heading == "E" ? ">" : "<";
    at[{c.x, c.y}] = c.robot + arrow;
    width = std::max(width, at[{c.x, c.y}].size());
  }
  if (socket && !at.count({0, 1})) at[{0, 1}] = "##";
  std::string out;
  for (int y = max_y; y >= min_y; --y) {
    std::string row = "    ";
    for (int x = min_x; x <= max_x; ++x) {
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
  out += fmt::format("counterexample to {}: shape {} ({}), {} entry, variant {}, K = {}, faults {}{}\n", c.property,
                     c.shape, c.sequence.empty() ? "seed only" : c.sequence, c.strategy, c.variant, c.free_robots,
                     c.faults, c.mutation == "none" ? "" : ", mutant " + c.mutation);
  out += fmt::format("{} step{}\n", t.steps.size(), t.steps.size() == 1 ? "" : "s");
  out += draw_cells(t.initial_cells, c.socket);
  for (const TraceStep& s : t.steps) {
    if (t.loop_start && s.index == *t.loop_start) out += "  -- the cycle starts here --\n";
    const std::string change = s.before == s.after ? s.before : s.before + " -> " + s.after;
    out += fmt::format("{:>4}  {:<6} {}: {}\n", s.index, s.robot, change, s.event);
    for (const TraceMessage& m : s.messages) {
      out += fmt::format("{:>12}{} {} -> {}{}\n", "", m.kind, m.sender.empty() ? "?" : m.sender, m.receiver,
                         m.delivered ? "" : "  (lost)");
    }
    if (s.cells) out += draw_cells(*s.cells, c.socket);
  }
  if (!t.violation.empty()) out += fmt::format("violation: {}\n", t.violation);
  return out;
}

}  // namespace morphcheck::reports
