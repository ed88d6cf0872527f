#include "morphcheck/model/site_state.hpp"

#include <fmt/format.h>

namespace morphcheck::model {

std::string_view to_string(ChildPhase p) {
  switch (p) {
    case ChildPhase::None: return "none";
    case ChildPhase::Phantom: return "phantom";
    case ChildPhase::AwaitInfo: return "awaiting-info";
    case ChildPhase::Informed: return "informed";
    case ChildPhase::InfoLost: return "info-lost";
  }
  return "?";
}

bool has_site(const Newcomer& n) {
  return n.state == SwarmState::LocateBeacon || n.state == SwarmState::Alignment ||
         n.state == SwarmState::Docking || (n.state == SwarmState::Recover && n.releasing);
}

std::string describe_free_state(const FreeRobot& f) {
  if (!f.present) return "absent";
  std::string s(to_string(f.robot.state));
  if (f.robot.granted) s += " (granted)";
  if (f.locked) s += " (locked)";
  if (f.robot.releasing) s += " (releasing)";
  return s;
}

}  // namespace morphcheck::model
