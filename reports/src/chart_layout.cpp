#include "chart_layout.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>

namespace morphcheck::reports::detail {

namespace {

constexpr std::array<const char*, 3> kFaceOrder{"back", "left", "right"};

/// Names robots as the trace names them: a free robot keeps its lifeline
/// when it becomes a node (`becomes`), so f1 and robot 1 are one line.
class Cast {
 public:
  explicit Cast(const Trace& t) {
    for (const std::string& n : t.config.node_names) robots_.insert(n);
    for (const TraceCell& c : t.initial_cells) robots_.insert(c.robot);
    for (const TraceStep& s : t.steps) {
      robots_.insert(s.robot);
      for (const TraceInput& in : s.inputs) robots_.insert(in.robot);
    }
    for (const TraceCell& c : t.initial_cells) robot(c.robot);
  }

  /// The robot's lifeline, made on first sight; -1 for words that name no robot.
  int robot(const std::string& name) {
    if (const auto it = by_name_.find(name); it != by_name_.end()) return it->second;
    if (!robots_.contains(name)) return -1;
    lines_.push_back({name, "", -1, ""});
    return by_name_[name] = static_cast<int>(lines_.size()) - 1;
  }
  /// The lifeline of a robot's face; the robot's own for "" and "front".
  /// `name` is the robot as the trace names it there (a node, once docked).
  int face(int robot, const std::string& face, const std::string& name) {
    if (robot < 0 || face.empty() || face == "front") return robot;
    const auto key = std::make_pair(robot, face);
    if (const auto it = faces_.find(key); it != faces_.end()) return it->second;
    lines_.push_back({face, name, robot, face});
    return faces_[key] = static_cast<int>(lines_.size()) - 1;
  }
  ChartEnd end(const std::string& name, const std::string& face_name) {
    const int r = robot(name);
    if (r < 0) return {-1, name};
    return {face(r, face_name, name), ""};
  }
  void becomes(int robot, const std::string& node, int step) {
    if (robot < 0 || node.empty() || by_name_.contains(node)) return;
    by_name_[node] = robot;
    lines_[static_cast<std::size_t>(robot)].subtitle = fmt::format("= robot {}, step {}", node, step);
  }

  /// The lifelines in drawing order (each robot, then its faces back, left,
  /// right) and, per lifeline made, its place in that order.
  std::pair<std::vector<Lifeline>, std::vector<int>> ordered() const {
    std::vector<Lifeline> out;
    std::vector<int> place(lines_.size(), -1);
    for (std::size_t r = 0; r < lines_.size(); ++r) {
      if (lines_[r].robot >= 0) continue;
      place[r] = static_cast<int>(out.size());
      out.push_back(lines_[r]);
      for (const char* f : kFaceOrder) {
        const auto it = faces_.find({static_cast<int>(r), f});
        if (it == faces_.end()) continue;
        place[static_cast<std::size_t>(it->second)] = static_cast<int>(out.size());
        out.push_back(lines_[static_cast<std::size_t>(it->second)]);
      }
    }
    for (Lifeline& l : out) {
      if (l.robot >= 0) l.robot = place[static_cast<std::size_t>(l.robot)];
    }
    return {out, place};
  }

 private:
  std::set<std::string> robots_;
  std::map<std::string, int> by_name_;
  std::map<std::pair<int, std::string>, int> faces_;
  std::vector<Lifeline> lines_;
};

std::string input_text(const TraceInput& in) {
  std::string s = fmt::format("{}: {}", in.robot, in.event);
  if (!in.face.empty()) s += " on " + in.face;
  return s + " -> " + in.after;
}

ChartRow row_of(Cast& cast, const TraceStep& s) {
  ChartRow row;
  row.step = s.index;
  row.actor = cast.robot(s.robot);
  row.before = s.before;
  row.after = s.after;
  row.event = s.event;
  row.fault = s.fault;
  row.becomes = s.becomes;
  for (const TraceMessage& m : s.messages) {
    row.messages.push_back({m.kind, cast.end(m.sender, m.sender_face), cast.end(m.receiver, m.receiver_face), m.delivered});
  }
  for (const TraceInput& in : s.inputs) {
    row.inputs.push_back({cast.face(cast.robot(in.robot), in.face, in.robot), input_text(in)});
  }
  return row;
}

void renumber(ChartEnd& e, const std::vector<int>& place) {
  if (e.lifeline >= 0) e.lifeline = place[static_cast<std::size_t>(e.lifeline)];
}

}  // namespace

ChartLayout chart_layout(const Trace& t) {
  ChartLayout layout;
  Cast cast(t);
  for (const TraceStep& s : t.steps) {
    layout.rows.push_back(row_of(cast, s));
    cast.becomes(layout.rows.back().actor, s.becomes, s.index);
  }
  auto [lines, place] = cast.ordered();
  layout.lifelines = std::move(lines);
  for (ChartRow& row : layout.rows) {
    if (row.actor >= 0) row.actor = place[static_cast<std::size_t>(row.actor)];
    for (ChartMessage& m : row.messages) {
      renumber(m.from, place);
      renumber(m.to, place);
    }
    for (ChartInput& in : row.inputs) {
      if (in.lifeline >= 0) in.lifeline = place[static_cast<std::size_t>(in.lifeline)];
    }
  }
  layout.loop_start = t.loop_start ? *t.loop_start : -1;
  layout.property = t.config.property;
  layout.violation = t.violation;
  const TraceConfig& c = t.config;
  layout.title = fmt::format("counterexample to {}: shape {}, {} entry, variant {}, K = {}, faults {}, world {}", c.property,
                             c.shape, c.strategy, c.variant, c.free_robots, c.faults, c.world);
  return layout;
}

}  // namespace morphcheck::reports::detail
