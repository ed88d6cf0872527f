#include "morphcheck/model/recruiter.hpp"

namespace morphcheck::model {

std::string_view to_string(FaceStatus s) {
  switch (s) {
    case FaceStatus::Closed: return "closed";
    case FaceStatus::Broadcasting: return "broadcasting";
    case FaceStatus::Paused: return "paused";
    case FaceStatus::Reserved: return "reserved";
    case FaceStatus::Filled: return "filled";
  }
  return "?";
}

std::string_view to_string(FaceEvent e) {
  switch (e) {
    case FaceEvent::Open: return "recruitment required";
    case FaceEvent::InRangeReceived: return "MSG-InRange received";
    case FaceEvent::TimerExpired: return "timer T ran out";
    case FaceEvent::DockingReadyReceived: return "MSG-DockingReady received";
    case FaceEvent::LockClosed: return "lock closed";
    case FaceEvent::LockFailed: return "lock failed to close";
    case FaceEvent::ReleaseReceived: return "MSG-Release received";
    case FaceEvent::GrantTimeout: return "grant timer T_g ran out";
  }
  return "?";
}

std::string_view event_name(FaceEvent e) {
  switch (e) {
    case FaceEvent::Open: return "open";
    case FaceEvent::InRangeReceived: return "heard-in-range";
    case FaceEvent::TimerExpired: return "timer-expired";
    case FaceEvent::DockingReadyReceived: return "heard-docking-ready";
    case FaceEvent::LockClosed: return "lock-closed";
    case FaceEvent::LockFailed: return "lock-failed";
    case FaceEvent::ReleaseReceived: return "heard-release";
    case FaceEvent::GrantTimeout: return "grant-timeout";
  }
  return "?";
}

FaceStep face_step(const ProtocolDef& def, const Face& face, FaceEvent event, FaceInput input) {
  const bool hardened = def.variant == Variant::Hardened;
  FaceStep step;
  step.next = face;
  switch (event) {
    case FaceEvent::Open:
      if (face.status == FaceStatus::Closed) {
        step.handled = true;
        step.next = {FaceStatus::Broadcasting, true};
      }
      break;
    case FaceEvent::InRangeReceived:
      if (!hardened && (face.status == FaceStatus::Broadcasting || face.status == FaceStatus::Paused)) {
        // Algorithm 2 lines 15-17: pause MSG-Recruitment, (re)start T_i.
        step.handled = true;
        step.next.status = FaceStatus::Paused;
        // The planted bugs: lock as soon as a robot says it sees the beacon;
        // or pause the beacon along with MSG-Recruitment.
        step.try_lock = def.mutation == Mutation::LockOnInRange;
        if (def.mutation == Mutation::BeaconOffOnPause) step.next.beacon = false;
      } else if (hardened && (face.status == FaceStatus::Broadcasting ||
                              (face.status == FaceStatus::Reserved && input.from_grantee))) {
        // The first MSG-InRange reserves the face; a grantee that repeats it
        // has not heard its grant yet, so the grant goes out again.
        step.handled = true;
        step.next.status = FaceStatus::Reserved;
        step.grant = true;
      }
      break;
    case FaceEvent::TimerExpired:
      if (face.status == FaceStatus::Paused) {
        step.handled = true;
        step.next = {FaceStatus::Broadcasting, true};
      }
      break;
    case FaceEvent::DockingReadyReceived:
      // `paper` locks on any MSG-DockingReady heard on a recruiting face;
      // `hardened` only on its grantee's, and only when its own proximity
      // sensors see a robot in the docking position.
      // The planted bug deaf-while-paused: `paper` listens only while it broadcasts.
      if ((!hardened && recruiting(face) && (def.mutation != Mutation::DeafWhilePaused || face.status == FaceStatus::Broadcasting)) ||
          (hardened && face.status == FaceStatus::Reserved && input.in_position)) {
        step.handled = true;
        step.try_lock = true;
      }
      break;
    case FaceEvent::LockClosed:
      if (recruiting(face)) {
        step.handled = true;
        step.next.status = FaceStatus::Filled;
        step.next.beacon = def.mutation == Mutation::BeaconStaysOn;
        step.robot_attached = true;
      }
      break;
    case FaceEvent::LockFailed:
      // Nothing changes: `paper` has consumed its one MSG-DockingReady, while
      // `hardened` will try again on the next copy.
      step.handled = recruiting(face);
      break;
    case FaceEvent::ReleaseReceived:
      // Every release is acknowledged, so its sender stops repeating it; only
      // the grantee's release (its grant token matches) reopens the face.
      if (hardened && face.status != FaceStatus::Closed) {
        step.handled = true;
        step.ack_release = true;
        if (face.status == FaceStatus::Reserved && input.from_grantee) step.next.status = FaceStatus::Broadcasting;
      }
      break;
    case FaceEvent::GrantTimeout:
      if (hardened && face.status == FaceStatus::Reserved) {
        step.handled = true;
        step.next.status = FaceStatus::Broadcasting;
      }
      break;
  }
  return step;
}

}  // namespace morphcheck::model
