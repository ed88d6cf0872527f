#include "morphcheck/model/newcomer.hpp"

namespace morphcheck::model {

std::string_view to_string(SwarmState s) {
  switch (s) {
    case SwarmState::Flocking: return "Flocking";
    case SwarmState::LocateBeacon: return "LocateBeacon";
    case SwarmState::Alignment: return "Alignment";
    case SwarmState::Docking: return "Docking";
    case SwarmState::Recover: return "Recover";
  }
  return "?";
}

std::string_view to_string(NewcomerEvent e) {
  switch (e) {
    case NewcomerEvent::HeardRecruitment: return "heard MSG-Recruitment";
    case NewcomerEvent::RecruitmentGone: return "no MSG-Recruitment any more, or a collision";
    case NewcomerEvent::BeaconSeen: return "beacon detected";
    case NewcomerEvent::BeaconLost: return "beacon lost";
    case NewcomerEvent::HeardExpelling: return "heard MSG-Expelling";
    case NewcomerEvent::Granted: return "heard MSG-Grant for itself";
    case NewcomerEvent::Aligned: return "aligned and ready";
    case NewcomerEvent::LockSensed: return "docking completed";
    case NewcomerEvent::Stalled: return "stalled";
    case NewcomerEvent::Recovered: return "recover done";
    case NewcomerEvent::ReleaseAcked: return "release acknowledged";
  }
  return "?";
}

std::string_view event_name(NewcomerEvent e) {
  switch (e) {
    case NewcomerEvent::HeardRecruitment: return "heard-recruitment";
    case NewcomerEvent::RecruitmentGone: return "recruitment-gone";
    case NewcomerEvent::BeaconSeen: return "beacon-seen";
    case NewcomerEvent::BeaconLost: return "beacon-lost";
    case NewcomerEvent::HeardExpelling: return "heard-expelling";
    case NewcomerEvent::Granted: return "heard-grant";
    case NewcomerEvent::Aligned: return "aligned";
    case NewcomerEvent::LockSensed: return "lock-sensed";
    case NewcomerEvent::Stalled: return "stalled";
    case NewcomerEvent::Recovered: return "recovered";
    case NewcomerEvent::ReleaseAcked: return "heard-release-ack";
  }
  return "?";
}

NewcomerStep newcomer_step(const ProtocolDef& def, const Newcomer& robot, NewcomerEvent event) {
  const bool hardened = def.variant == Variant::Hardened;
  NewcomerStep step;
  step.next = robot;
  auto go = [&](SwarmState s, Message sent = Message::None) {
    step.handled = true;
    step.next.state = s;
    step.sent = sent;
  };
  switch (robot.state) {
    case SwarmState::Flocking:
      if (event == NewcomerEvent::HeardRecruitment) go(SwarmState::LocateBeacon);
      break;
    case SwarmState::LocateBeacon:
      if (event == NewcomerEvent::RecruitmentGone) go(SwarmState::Flocking);
      // MSG-InRange is one-shot in `paper`; `hardened` repeats it until granted or expelled.
      if (event == NewcomerEvent::BeaconSeen) go(SwarmState::Alignment, Message::InRange);
      break;
    case SwarmState::Alignment:
      // A hardened grantee ignores MSG-Expelling: the recruiter addresses it to the others.
      if (event == NewcomerEvent::BeaconLost || (event == NewcomerEvent::HeardExpelling && !robot.granted)) {
        go(SwarmState::Flocking);
        step.next.granted = false;
      }
      if (event == NewcomerEvent::Granted && hardened && !robot.granted) {
        step.handled = true;
        step.next.granted = true;
      }
      // The hardened variant docks only on its own grant: the tie-break.
      if (event == NewcomerEvent::Aligned && (!hardened || robot.granted)) go(SwarmState::Docking, Message::DockingReady);
      break;
    case SwarmState::Docking:
      if (event == NewcomerEvent::LockSensed) {
        step.handled = true;
        step.joins_organism = true;
        step.next = Newcomer{};
      }
      break;
    case SwarmState::Recover:
      if (event == NewcomerEvent::Recovered && !robot.releasing) go(SwarmState::Flocking);
      if (event == NewcomerEvent::ReleaseAcked && robot.releasing) {
        step.handled = true;
        step.next.releasing = false;
      }
      // Hardened: a robot latched while it backs off is docked all the
      // same; the physical fact wins over the recovery it had begun. The
      // paper's FSM only completes docking from Docking (table 2, #8).
      if (event == NewcomerEvent::LockSensed && hardened) {
        step.handled = true;
        step.joins_organism = true;
        step.next = Newcomer{};
      }
      break;
  }
  if (event == NewcomerEvent::Stalled && robot.state != SwarmState::Recover && robot.state != SwarmState::Flocking) {
    // A hardened robot that held a grant tells the recruiter it gave up, so
    // the face is not reserved for a robot that left.
    const bool held_grant = hardened && (robot.granted || robot.state == SwarmState::Docking);
    go(SwarmState::Recover, held_grant ? Message::Release : Message::None);
    step.next.granted = false;
    step.next.releasing = held_grant;
  }
  return step;
}

Repeats newcomer_repeats(const ProtocolDef& def, const Newcomer& robot) {
  Repeats r;
  if (def.variant == Variant::Paper) {
    r.expelling = robot.state == SwarmState::Alignment;
    return r;
  }
  r.in_range = robot.state == SwarmState::Alignment && !robot.granted;
  r.docking_ready = robot.state == SwarmState::Docking;
  r.release = robot.state == SwarmState::Recover && robot.releasing;
  return r;
}

std::string describe(const Newcomer& robot) {
  std::string s(to_string(robot.state));
  if (robot.granted) s += " (granted)";
  if (robot.releasing) s += " (releasing)";
  return s;
}

}  // namespace morphcheck::model
