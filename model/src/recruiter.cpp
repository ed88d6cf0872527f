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
  }
  return "?";
}

FaceStep face_step(const ProtocolDef& def, const Face& face, FaceEvent event) {
  const bool hardened = def.variant == Variant::Hardened;
  FaceStep step;
  step.next = face;
  const bool recruiting = face.status == FaceStatus::Broadcasting || face.status == FaceStatus::Paused ||
                          face.status == FaceStatus::Reserved;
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
      } else if (hardened && face.status == FaceStatus::Broadcasting) {
        step.handled = true;
        step.next.status = FaceStatus::Reserved;
        step.grant = true;
      }
      break;
    case FaceEvent::TimerExpired:
      if (face.status == FaceStatus::Paused) {
        step.handled = true;
        step.next.status = FaceStatus::Broadcasting;
      }
      break;
    case FaceEvent::DockingReadyReceived:
      // `paper` locks on any MSG-DockingReady heard on a recruiting face;
      // `hardened` only hears it from the robot it granted the face to.
      if ((!hardened && recruiting) || (hardened && face.status == FaceStatus::Reserved)) {
        step.handled = true;
        step.try_lock = true;
      }
      break;
    case FaceEvent::LockClosed:
      if (recruiting) {
        step.handled = true;
        step.next.status = FaceStatus::Filled;
        step.next.beacon = def.mutation == Mutation::BeaconStaysOn;
        step.robot_attached = true;
      }
      break;
    case FaceEvent::LockFailed:
      // Nothing changes: `paper` has consumed its one MSG-DockingReady, while
      // `hardened` will try again on the next copy.
      step.handled = recruiting;
      break;
    case FaceEvent::ReleaseReceived:
      if (hardened && face.status == FaceStatus::Reserved) {
        step.handled = true;
        step.next.status = FaceStatus::Broadcasting;
        step.ack_release = true;
      }
      break;
  }
  return step;
}

}  // namespace morphcheck::model
