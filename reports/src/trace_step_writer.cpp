#include "trace_step_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "morphcheck/model/describe.hpp"

namespace morphcheck::reports::detail {

namespace {

std::string heading_letter(organisms::Heading h) {
  if (h == organisms::kNorth) return "N";
  if (h.x == 1) return "E";
  if (h.y == -1) return "S";
  return "W";
}

TraceInput trace_input(const model::CoreInput& in, std::string robot) {
  const model::EventWords w = model::words_of(in.event);
  return TraceInput{std::move(robot), w.name, w.face, w.in_position, w.count, w.sequence, in.after};
}

/// What a step that is only a fault is (model::is_fault_step), for the
/// trace's optional `fault`; empty for a protocol step.
std::string fault_word(const model::Label& l) {
  if (!model::is_fault_step(l)) return {};
  switch (l.kind) {
    case model::StepKind::Stall: return "stall";
    case model::StepKind::Die: return "death";
    case model::StepKind::CopyLost: return l.crosstalk ? "crosstalk" : "copy-lost";
    case model::StepKind::ReceiveDockingReady: return "dock-fail";
    case model::StepKind::ReceiveInfo: return "bus-loss";
    case model::StepKind::LeaveLocate: return "ir-loss";
    default: return {};
  }
}

}  // namespace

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

FreeRoster::FreeRoster(const model::Decoded& d, int slots) {
  for (int k = 0; k < slots; ++k) if (d.free_code[k] != 0) add(d.free_code[k]);
}

std::size_t FreeRoster::pick(std::uint16_t code) const {
  for (std::size_t i = 0; i < robots_.size(); ++i) if (robots_[i].code == code) return i;
  throw std::logic_error("trace: no free robot in the acting state");
}

void FreeRoster::reconcile(const model::AbstractModel& m, const model::Decoded& next) {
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

std::vector<std::pair<std::string, std::uint16_t>> FreeRoster::entries() const {
  std::vector<std::pair<std::string, std::uint16_t>> out;
  for (const Robot& r : robots_) out.emplace_back(r.name, r.code);
  return out;
}

void FreeRoster::add(std::uint16_t code) { robots_.push_back({fmt::format("f{}", ++issued_), code}); }

TraceStepWriter::TraceStepWriter(const model::AbstractModel& m, const model::Decoded& initial)
    : m_(&m), roster_(initial, m.free_slots()) {}

TraceStep TraceStepWriter::write(int index, const model::Decoded& d, std::uint64_t packed, const model::Decoded& next,
                                 const std::vector<model::CoreInput>& inputs) {
  const model::AbstractModel& m = *m_;
  const organisms::Tree& tree = m.instance().target;
  const model::Label label = model::Label::unpack(packed);
  TraceStep step;
  step.index = index;
  std::string actor;
  std::size_t slot = 0;
  if (model::taken_by_free_robot(label)) {
    slot = roster_.pick(label.actor);
    actor = roster_.name(slot);
  }
  const model::StepNote note = model::describe_step(m, d, label, actor);
  // What each robot's controller was fed, named as the trace names robots
  // (the roster before the step).
  for (const model::CoreInput& in : inputs) {
    std::string who = in.free_robot ? (in.free_code == label.actor && model::taken_by_free_robot(label)
                                           ? actor : roster_.name(roster_.pick(in.free_code)))
                                    : tree.display_name(in.node);
    step.inputs.push_back(trace_input(in, std::move(who)));
  }
  if (note.by_free_robot) {
    if (note.free_code_after == 0) {
      roster_.remove(slot);
      if (note.node != organisms::kNoNode) step.becomes = tree.display_name(note.node);
      step.event = fmt::format("{} (was {})", note.event, actor);
    } else {
      roster_.set(slot, note.free_code_after);
      step.event = note.event;
    }
    step.robot = actor;
  } else {
    step.robot = tree.display_name(note.node);
    step.event = note.event;
  }
  roster_.reconcile(m, next);
  step.before = note.before;
  step.after = note.after;
  // The organism robot's end of a message is the face of the step's site
  // (the bus's MSG-NewRobotAttached goes to "the organism", no robot).
  const bool has_site = label.site < m.sites().size();
  const std::string recruiter = has_site ? tree.display_name(m.sites()[label.site].recruiter) : std::string();
  const std::string side = has_site ? std::string(organisms::side_name(m.sites()[label.site].side)) : std::string();
  for (const model::MessageNote& msg : note.messages) {
    TraceMessage out{std::string(model::wire_name(msg.kind)), msg.sender, msg.receiver, msg.delivered, "", ""};
    if (has_site && msg.kind != model::Message::NewRobotAttached) {
      if (msg.sender == recruiter) out.sender_face = side;
      if (msg.receiver == recruiter) out.receiver_face = side;
    }
    step.messages.push_back(std::move(out));
  }
  step.fault = fault_word(label);
  auto before_cells = organism_cells(m, d);
  auto after_cells = organism_cells(m, next);
  if (after_cells.size() != before_cells.size()) step.cells = std::move(after_cells);
  return step;
}

}  // namespace morphcheck::reports::detail
