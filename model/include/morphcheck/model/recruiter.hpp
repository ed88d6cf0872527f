#pragma once
// One recruiting face of an organism robot (Recruitment state of Fig. 4):
// beacon, MSG-Recruitment, the timer T_i, the hardened grant and the lock.

#include <cstdint>
#include <string_view>

#include "morphcheck/model/messages.hpp"
#include "morphcheck/model/protocol.hpp"

namespace morphcheck::model {

enum class FaceStatus : std::uint8_t {
  Closed,        // not (yet) recruiting on this face
  Broadcasting,  // beacon on, MSG-Recruitment repeated
  Paused,        // paper: beacon on, MSG-Recruitment paused after MSG-InRange until T_i runs out
  Reserved,      // hardened: beacon on, face granted to one robot
  Filled,        // a robot is locked on this face
};
std::string_view to_string(FaceStatus s);

struct Face {
  FaceStatus status = FaceStatus::Closed;
  bool beacon = false;
  friend bool operator==(const Face&, const Face&) = default;
};

enum class FaceEvent : std::uint8_t {
  Open,                  // the strategy wants a child here
  InRangeReceived,       // MSG-InRange heard on this face
  TimerExpired,          // paper: T_i ran out
  DockingReadyReceived,  // MSG-DockingReady heard on this face
  LockClosed,            // the lock this face attempted has closed
  LockFailed,            // ... or failed to close (dock-fail fault)
  ReleaseReceived,       // hardened: MSG-Release heard
  GrantTimeout,          // hardened: nothing heard from the grantee for T_g
};
inline constexpr int kFaceEvents = 8;
std::string_view to_string(FaceEvent e);
/// The machine name used in trace files ("heard-in-range", ...).
std::string_view event_name(FaceEvent e);

/// What the face's sensors and the message itself tell it besides the event.
struct FaceInput {
  /// DockingReadyReceived: the face's own proximity sensors see a robot at
  /// the docking position (hardened locks only then: "lock only what is there").
  bool in_position = true;
  /// InRangeReceived and ReleaseReceived, hardened: the message comes from the
  /// robot the face is reserved for (messages carry their sender and grant).
  bool from_grantee = false;
};

struct FaceStep {
  bool handled = false;
  Face next;
  bool try_lock = false;          // start the mechanical lock
  bool grant = false;             // hardened: MSG-Grant to the sender
  bool ack_release = false;       // hardened: confirm a release
  bool robot_attached = false;    // the lock closed: a robot is counted on this face
};

/// One step of a recruiting face.
FaceStep face_step(const ProtocolDef& def, const Face& face, FaceEvent event, FaceInput input = {});

/// Whether MSG-Recruitment is being repeated on the face.
inline bool recruits(const Face& f) { return f.status == FaceStatus::Broadcasting; }
/// Whether the face is recruiting at all (beacon on, waiting for a robot).
inline bool recruiting(const Face& f) {
  return f.status == FaceStatus::Broadcasting || f.status == FaceStatus::Paused || f.status == FaceStatus::Reserved;
}
/// Hardened: the face repeats MSG-Expelling to every robot but its grantee.
inline bool expels(const ProtocolDef& def, const Face& f) {
  return def.variant == Variant::Hardened && f.status == FaceStatus::Reserved;
}

}  // namespace morphcheck::model
