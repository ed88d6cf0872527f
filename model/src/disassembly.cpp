#include "morphcheck/model/disassembly.hpp"

#include <fmt/format.h>

namespace morphcheck::model {

std::string_view to_string(DisassemblyPhase p) {
  switch (p) {
    case DisassemblyPhase::Waiting: return "waiting";
    case DisassemblyPhase::Unlocking: return "unlocking";
    case DisassemblyPhase::BackingOff: return "backing off";
  }
  return "?";
}

std::string_view to_string(DisassemblyEvent e) {
  switch (e) {
    case DisassemblyEvent::Required: return "disassembly required";
    case DisassemblyEvent::UnDockedReceived: return "MSG-UnDocked received";
    case DisassemblyEvent::ChildLinkLost: return "child's link open for T_u";
    case DisassemblyEvent::FrontUnlocked: return "front lock open";
    case DisassemblyEvent::BackedOff: return "undocking completed";
  }
  return "?";
}

std::string_view event_name(DisassemblyEvent e) {
  switch (e) {
    case DisassemblyEvent::Required: return "disassembly-required";
    case DisassemblyEvent::UnDockedReceived: return "heard-undocked";
    case DisassemblyEvent::ChildLinkLost: return "child-link-lost";
    case DisassemblyEvent::FrontUnlocked: return "front-unlocked";
    case DisassemblyEvent::BackedOff: return "backed-off";
  }
  return "?";
}

OrganismRobot stop_recruiting(const OrganismRobot& robot) {
  OrganismRobot r = robot;
  for (Face& f : r.faces) {
    if (f.status != FaceStatus::Filled) f = Face{};
    f.beacon = false;
  }
  return r;
}

namespace {

/// "If only one of its docking units is connected" (its front): undock.
void undock_if_alone(DisassemblyStep& step) {
  if (step.next.phase != DisassemblyPhase::Waiting || step.next.any_child()) return;
  step.next.phase = DisassemblyPhase::Unlocking;
  step.unlock_front = true;
}

}  // namespace

DisassemblyStep begin_disassembly(const ProtocolDef&, const OrganismRobot& robot) {
  DisassemblyStep step;
  step.handled = true;
  for (Side s : organisms::kAllSides) {
    step.next.child[static_cast<int>(s)] = robot.face(s).status == FaceStatus::Filled;
  }
  undock_if_alone(step);
  return step;
}

DisassemblyStep disassembly_step(const ProtocolDef& def, const Disassembling& robot, const DisassemblyInput& in) {
  const bool hardened = def.variant == Variant::Hardened;
  DisassemblyStep step;
  step.next = robot;
  const int side = static_cast<int>(in.side);
  switch (in.event) {
    case DisassemblyEvent::Required:
      break;  // already disassembling
    case DisassemblyEvent::UnDockedReceived:
      if (robot.phase == DisassemblyPhase::Waiting && robot.child[side] && (!hardened || in.from_child)) {
        step.handled = true;
        step.next.child[side] = false;
        undock_if_alone(step);
      }
      break;
    case DisassemblyEvent::ChildLinkLost:
      if (hardened && robot.phase == DisassemblyPhase::Waiting && robot.child[side]) {
        step.handled = true;
        step.next.child[side] = false;
        undock_if_alone(step);
      }
      break;
    case DisassemblyEvent::FrontUnlocked:
      if (robot.phase == DisassemblyPhase::Unlocking) {
        step.handled = true;
        step.next.phase = DisassemblyPhase::BackingOff;
        step.back_off = true;
      }
      break;
    case DisassemblyEvent::BackedOff:
      // MSG-UnDocked goes once the robot is clear, so the parent that frees
      // its face on it will not back into a robot still at its face.
      if (robot.phase == DisassemblyPhase::BackingOff) {
        step.handled = true;
        step.sent = Message::UnDocked;
        step.leaves_organism = true;
      }
      break;
  }
  return step;
}

std::string describe(const Disassembling& robot) {
  if (robot.phase != DisassemblyPhase::Waiting) return fmt::format("Disassembly ({})", to_string(robot.phase));
  std::string faces;
  for (Side s : organisms::kAllSides) {
    if (robot.child_on(s)) faces += fmt::format("{}{}", faces.empty() ? "" : ", ", organisms::side_name(s));
  }
  return fmt::format("Disassembly (waiting for {})", faces);
}

}  // namespace morphcheck::model
