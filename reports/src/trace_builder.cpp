#include "morphcheck/reports/trace_builder.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "morphcheck/model/describe.hpp"

namespace morphcheck::reports {

namespace {

std::string heading_letter(organisms::Heading h) {
  if (h == organisms::kNorth) return "N";
  if (h.x == 1) return "E";
  if (h.y == -1) return "S";
  return "W";
}

std::vector<TraceCell> organism_cells(const model::AbstractModel& m, const model::Decoded& d) {
  std::vector<TraceCell> cells;
  const organisms::Tree& t = m.instance().target;
  for (organisms::NodeId n = 0; n < t.size(); ++n) {
    if (!m.node_present(d, n)) continue;
    const organisms::Placement& p = m.layout().placement(n);
    cells.push_back({t.display_name(n), p.cell.x, p.cell.y, heading_letter(p.heading)});
  }
  return cells;
}

/// The free robots of a trace, each with a stable name and its current code.
class FreeRoster {
 public:
  explicit FreeRoster(const model::Decoded& d, int slots) {
    for (int k = 0; k < slots; ++k) if (d.free_code[k] != 0) add(d.free_code[k]);
  }
  /// The lowest-numbered robot in local state `code`.
  std::size_t pick(std::uint16_t code) const {
    for (std::size_t i = 0; i < robots_.size(); ++i) if (robots_[i].code == code) return i;
    throw std::logic_error("trace: no free robot in the acting state");
  }
  const std::string& name(std::size_t i) const { return robots_[i].name; }
  void set(std::size_t i, std::uint16_t code) { robots_[i].code = code; }
  void remove(std::size_t i) { robots_.erase(robots_.begin() + static_cast<std::ptrdiff_t>(i)); }
  /// Brings the roster in line with the multiset of a state: robots whose
  /// state another step changed (a lock closing on them) follow, preferring
  /// the same site; robots that appear are newcomers from outside.
  void reconcile(const model::AbstractModel& m, const model::Decoded& next) {
    std::vector<std::uint16_t> want;
    for (int k = 0; k < m.free_slots(); ++k) if (next.free_code[k] != 0) want.push_back(next.free_code[k]);
    std::vector<bool> matched(robots_.size(), false);
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      auto it = std::find(want.begin(), want.end(), robots_[i].code);
      if (it != want.end()) { matched[i] = true; want.erase(it); }
    }
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      if (matched[i] || want.empty()) continue;
      const auto site = m.free_robot(robots_[i].code).site;
      auto it = std::find_if(want.begin(), want.end(), [&](std::uint16_t c) { return m.free_robot(c).site == site; });
      if (it == want.end()) it = want.begin();
      robots_[i].code = *it;
      want.erase(it);
    }
    for (std::uint16_t c : want) add(c);
  }

 private:
  struct Robot { std::string name; std::uint16_t code; };
  void add(std::uint16_t code) { robots_.push_back({fmt::format("f{}", ++issued_), code}); }
  std::vector<Robot> robots_;
  int issued_ = 0;
};

/// Re-expands one state and keeps the core inputs of the successor the
/// counterexample took: the same code path as the search, recording on.
class InputCatcher final : public model::SuccessorSink {
 public:
  InputCatcher(std::uint64_t label, const std::vector<std::uint64_t>& next) : label_(label), next_(next) {}
  bool wants_inputs() const override { return true; }
  void inputs(const std::vector<model::CoreInput>& in) override { pending_ = in; }
  void operator()(const std::uint64_t* words, model::Label label) override {
    if (found_ || label.pack() != label_ || !std::equal(next_.begin(), next_.end(), words)) return;
    found_ = true;
    inputs_ = pending_;
  }
  bool found() const { return found_; }
  const std::vector<model::CoreInput>& inputs() const { return inputs_; }

 private:
  std::uint64_t label_;
  const std::vector<std::uint64_t>& next_;
  std::vector<model::CoreInput> pending_;
  std::vector<model::CoreInput> inputs_;
  bool found_ = false;
};

TraceInput trace_input(const model::CoreInput& in, std::string robot) {
  const model::EventWords w = model::words_of(in.event);
  return TraceInput{std::move(robot), w.name, w.face, w.in_position, w.count, w.sequence, in.after};
}

}  // namespace

Trace build_trace(const checker::ProtocolSystem& system, const checker::Counterexample& cx,
                  properties::PropertyId property, const std::string& shape_name) {
  const model::AbstractModel& m = system.model();
  const organisms::Tree& tree = m.instance().target;
  Trace trace;
  TraceConfig& c = trace.config;
  c.shape = shape_name;
  c.sequence = tree.sequence();
  for (organisms::NodeId n = 0; n < tree.size(); ++n) c.node_names.push_back(tree.display_name(n));
  c.strategy = std::string(model::to_string(m.protocol().strategy));
  c.variant = std::string(model::to_string(m.protocol().variant));
  c.mutation = std::string(model::to_string(m.protocol().mutation));
  c.free_robots = m.instance().free_robots;
  c.faults = model::to_string(m.instance().faults);
  c.socket = m.instance().grid.socket;
  c.jostling = m.instance().jostling;
  c.world = std::string(model::to_string(m.instance().world));
  c.property = std::string(properties::info(property).name);

  model::Decoded d;
  model::Decoded next;
  model::GeometryCache cache;
  m.decode(cx.states.front().data(), d);
  trace.initial_cells = organism_cells(m, d);
  FreeRoster roster(d, m.free_slots());
  for (std::size_t i = 0; i < cx.labels.size(); ++i) {
    const model::Label label = model::Label::unpack(cx.labels[i]);
    m.decode(cx.states[i + 1].data(), next);
    TraceStep step;
    step.index = static_cast<int>(i);
    std::string actor;
    std::size_t slot = 0;
    if (model::taken_by_free_robot(label.kind)) {
      slot = roster.pick(label.actor);
      actor = roster.name(slot);
    }
    const model::StepNote note = model::describe_step(m, d, label, actor);
    // What each robot's controller was fed, named as the trace names robots.
    InputCatcher catcher(cx.labels[i], cx.states[i + 1]);
    m.successors(d, m.open_sites(d, cache), catcher);
    for (const model::CoreInput& in : catcher.inputs()) {
      std::string who = in.free_robot ? (in.free_code == label.actor && model::taken_by_free_robot(label.kind)
                                             ? actor : roster.name(roster.pick(in.free_code)))
                                      : tree.display_name(in.node);
      step.inputs.push_back(trace_input(in, std::move(who)));
    }
    if (note.by_free_robot) {
      if (note.free_code_after == 0) {
        roster.remove(slot);
        if (note.node != organisms::kNoNode) step.becomes = tree.display_name(note.node);
        step.event = fmt::format("{} (was {})", note.event, actor);
      } else {
        roster.set(slot, note.free_code_after);
        step.event = note.event;
      }
      step.robot = actor;
    } else {
      step.robot = tree.display_name(note.node);
      step.event = note.event;
    }
    roster.reconcile(m, next);
    step.before = note.before;
    step.after = note.after;
    for (const model::MessageNote& msg : note.messages) {
      step.messages.push_back({std::string(model::wire_name(msg.kind)), msg.sender, msg.receiver, msg.delivered});
    }
    auto before_cells = organism_cells(m, d);
    auto after_cells = organism_cells(m, next);
    if (after_cells.size() != before_cells.size()) step.cells = after_cells;
    trace.steps.push_back(std::move(step));
    d = next;
  }
  // Say why the end of the trace violates the property.
  const properties::Evaluator& eval = system.evaluator();
  if (cx.ends_with_violating_step) {
    model::Decoded src;
    m.decode(cx.states[cx.states.size() - 2].data(), src);
    const model::Label last = model::Label::unpack(cx.labels.back());
    trace.violation = eval.explain(property, src, m.open_sites(src, cache), &last);
  } else {
    trace.violation = eval.explain(property, d, m.open_sites(d, cache), nullptr);
  }
  return trace;
}

}  // namespace morphcheck::reports
