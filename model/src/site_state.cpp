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
    case ChildPhase::Misinformed: return "misinformed";
  }
  return "?";
}

bool has_site(const FreeRobot& f) {
  const SwarmState s = f.robot.state;
  return s == SwarmState::LocateBeacon || s == SwarmState::Alignment || s == SwarmState::Docking || f.spot != Spot::Away ||
         f.robot.releasing || f.locked;
}

std::string describe_free_state(const FreeRobot& f) {
  if (!f.present) return "absent";
  std::string s = f.dead ? fmt::format("dead ({})", describe(f.robot)) : describe(f.robot);
  if (f.locked) s += " (locked)";
  if (f.robot.state == SwarmState::Recover && f.spot != Spot::Away) s += fmt::format(" at the {}", to_string(f.spot));
  return s;
}

}  // namespace morphcheck::model
