#include "morphcheck/model/face_timers.hpp"

namespace morphcheck::model {

std::string_view to_string(FaceTimer t) {
  switch (t) {
    case FaceTimer::None: return "none";
    case FaceTimer::InRangeSilence: return "T_i";
    case FaceTimer::GrantLapse: return "T_g";
  }
  return "?";
}

int FaceTimerSteps::of(FaceTimer t) const {
  switch (t) {
    case FaceTimer::None: return 0;
    case FaceTimer::InRangeSilence: return inrange_silence;
    case FaceTimer::GrantLapse: return grant_lapse;
  }
  return 0;
}

FaceTimer face_timer(const ProtocolDef& def, const Face& face) {
  if (face.status == FaceStatus::Paused) return FaceTimer::InRangeSilence;
  if (face.status == FaceStatus::Reserved && def.variant == Variant::Hardened) return FaceTimer::GrantLapse;
  return FaceTimer::None;
}

bool restarts_timer(const ProtocolDef& def, const Face& before, FaceEvent event, const FaceInput& input) {
  switch (face_timer(def, before)) {
    case FaceTimer::None: return false;
    case FaceTimer::InRangeSilence: return event == FaceEvent::InRangeReceived;
    case FaceTimer::GrantLapse:
      return input.from_grantee && (event == FaceEvent::InRangeReceived || event == FaceEvent::DockingReadyReceived ||
                                    event == FaceEvent::ReleaseReceived);
  }
  return false;
}

FaceEvent expiry_event(FaceTimer t) {
  return t == FaceTimer::GrantLapse ? FaceEvent::GrantTimeout : FaceEvent::TimerExpired;
}

}  // namespace morphcheck::model
