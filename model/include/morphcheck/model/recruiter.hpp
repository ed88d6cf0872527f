#pragma once
// One recruiting face of an organism robot (Recruitment state of Fig. 4):
// beacon, MSG-Recruitment, the timer T_i and the lock.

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
  Open,                // the strategy wants a child here
  InRangeReceived,     // MSG-InRange heard on this face
  TimerExpired,        // T_i ran out
  DockingReadyReceived,
  LockClosed,          // the lock this face attempted has closed
  LockFailed,          // ... or failed to close (dock-fail fault)
  ReleaseReceived,     // hardened: the granted robot gave up
};
std::string_view to_string(FaceEvent e);

struct FaceStep {
  bool handled = false;
  Face next;
  bool try_lock = false;          // start the mechanical lock
  bool grant = false;             // hardened: reserve the face for the sender
  bool ack_release = false;       // hardened: confirm a release
  bool robot_attached = false;    // hand over the organism info, propagate MSG-NewRobotAttached
};

/// One step of a recruiting face.
FaceStep face_step(const ProtocolDef& def, const Face& face, FaceEvent event);

/// Whether MSG-Recruitment is being repeated on the face.
inline bool recruits(const Face& f) { return f.status == FaceStatus::Broadcasting; }

}  // namespace morphcheck::model
