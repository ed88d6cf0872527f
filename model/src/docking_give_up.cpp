#include "morphcheck/model/docking_give_up.hpp"

namespace morphcheck::model {

std::string_view to_string(DockingGiveUp g) {
  switch (g) {
    case DockingGiveUp::Off: return "off";
    case DockingGiveUp::AfterDelivery: return "after-delivery";
    case DockingGiveUp::AnyTime: return "any-time";
  }
  return "?";
}

std::optional<DockingGiveUp> parse_docking_give_up(std::string_view text) {
  for (DockingGiveUp g : {DockingGiveUp::Off, DockingGiveUp::AfterDelivery, DockingGiveUp::AnyTime}) {
    if (text == to_string(g)) return g;
  }
  return std::nullopt;
}

bool may_give_up_docking(const ProtocolDef& def, const FaultSet& faults, DockingGiveUp mode, const SiteState& st) {
  switch (mode) {
    case DockingGiveUp::Off: return false;
    case DockingGiveUp::AnyTime: return true;
    case DockingGiveUp::AfterDelivery: break;
  }
  if (def.variant == Variant::Paper) return !st.ready_pending;
  if (faults.loses(Message::DockingReady) || faults.dock_fail) return true;
  // The robot holds the docking position (it is in Docking) and is the grantee.
  return !face_step(def, st.face, FaceEvent::DockingReadyReceived, FaceInput{true, true}).try_lock;
}

}  // namespace morphcheck::model
