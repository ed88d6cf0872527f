// Steps of the free robots: each distinct local state once, since robots
// in one state are interchangeable.

#include "step_context.hpp"

namespace morphcheck::model {

void AbstractModel::free_robot_steps(StepContext& c) const {

  // Runs the core's step for one robot and event; `extra` writes whatever
  // else the step changes and emits the successor.
  auto robot_step = [&](int slot, const FreeRobot& f, NewcomerEvent ev, StepKind kind, int site,
                        auto&& extra) {
    const NewcomerStep step = newcomer_step(c.def, f.robot, ev);
    if (!step.handled) return;
    c.b.begin();
    if (!step.joins_organism) c.b.set_free(slot, FreeRobot{true, step.next, static_cast<std::uint8_t>(site), false});
    Label label{kind, static_cast<std::uint8_t>(site), c.d.free_code[slot]};
    extra(step, label);
  };
  auto plain = [&](const NewcomerStep&, Label& label) { c.b.emit(label); };
  // `paper`'s one-shot messages (MSG-InRange, MSG-DockingReady) are either in
  // flight to the face, for a later step to receive, or lost; `hardened`
  // repeats them, so they need no record.
  auto send_one_shot = [&](int slot, int s, bool SiteState::*pending, Message kind) {
    return [&, slot, s, pending, kind](const NewcomerStep& step, Label& label) {
      const SiteState& st = site(c.d, s);
      if (!c.paper) { c.b.emit(label); return; }
      if (st.face.status != FaceStatus::Filled) {
        SiteState ns = st;
        ns.*pending = true;
        c.b.set_site(s, ns);
      }
      c.b.emit(label);
      if (c.faults.loses(kind)) {
        c.b.begin();
        c.b.set_free(slot, FreeRobot{true, step.next, static_cast<std::uint8_t>(s), false});
        label.delivered = false;
        c.b.emit(label);
      }
    };
  };


  // ---- free robots --------------------------------------------------------
  for (int slot = 0; slot < c.slots; ++slot) {
    const std::uint16_t code = c.d.free_code[slot];
    if (code == 0 || (slot > 0 && code == c.d.free_code[slot - 1])) continue;  // robots in one state are interchangeable
    const FreeRobot& f = free_book_[code];
    const int s = f.site;
    switch (f.robot.state) {
      case SwarmState::Flocking:
        for (int t = 0; t < c.sites; ++t) {
          if (recruits(site(c.d, t).face) && c.is_open(t)) {
            robot_step(slot, f, NewcomerEvent::HeardRecruitment, StepKind::HearRecruitment, t, plain);
          }
        }
        break;
      case SwarmState::LocateBeacon: {
        const SiteState& st = site(c.d, s);
        if (!recruits(st.face) || !c.is_open(s) || c.heading[s] >= 2) {
          robot_step(slot, f, NewcomerEvent::RecruitmentGone, StepKind::LeaveLocate, s, plain);
        }
        if (st.face.beacon && c.is_open(s)) {
          robot_step(slot, f, NewcomerEvent::BeaconSeen, StepKind::SeeBeacon, s,
                     send_one_shot(slot, s, &SiteState::in_range_pending, Message::InRange));
        }
        if (c.faults.stall) robot_step(slot, f, NewcomerEvent::Stalled, StepKind::Stall, s, plain);
        break;
      }
      case SwarmState::Alignment: {
        const SiteState& st = site(c.d, s);
        if (!st.face.beacon) robot_step(slot, f, NewcomerEvent::BeaconLost, StepKind::LoseBeacon, s, plain);
        // `paper`: a competitor aligning at the same face repeats MSG-Expelling;
        // `hardened`: the recruiter expels robots it did not grant the face to.
        const bool expelled = c.paper ? c.aligning[s] >= 2 : (st.face.status == FaceStatus::Reserved && !f.robot.granted);
        if (expelled) robot_step(slot, f, NewcomerEvent::HeardExpelling, StepKind::HearExpelling, s, plain);
        if (!c.paper && !f.robot.granted) {
          const FaceStep fs = face_step(c.def, st.face, FaceEvent::InRangeReceived);
          if (fs.handled && fs.grant) {
            robot_step(slot, f, NewcomerEvent::Granted, StepKind::Grant, s, [&](const NewcomerStep&, Label& label) {
              SiteState ns = st;
              ns.face = fs.next;
              c.b.set_site(s, ns);
              c.b.emit(label);
            });
          }
        }
        if (st.face.beacon) {
          robot_step(slot, f, NewcomerEvent::Aligned, StepKind::Align, s,
                     send_one_shot(slot, s, &SiteState::ready_pending, Message::DockingReady));
        }
        if (c.may_stall(s)) robot_step(slot, f, NewcomerEvent::Stalled, StepKind::Stall, s, plain);
        break;
      }
      case SwarmState::Docking:
        if (f.locked) {
          robot_step(slot, f, NewcomerEvent::LockSensed, StepKind::SenseLock, s, [&](const NewcomerStep&, Label& label) {
            c.b.clear_free(slot);
            // Another robot joins from outside while the shape is unfinished.
            if (!finished(c.d)) c.b.add_free(free_book_[flocking_code_]);
            c.b.emit(label);
          });
          break;
        }
        if (c.may_stall(s)) robot_step(slot, f, NewcomerEvent::Stalled, StepKind::Stall, s, plain);
        break;
      case SwarmState::Recover:
        if (!f.robot.releasing) {
          robot_step(slot, f, NewcomerEvent::Recovered, StepKind::Recover, 0, plain);
        } else {
          const SiteState& st = site(c.d, s);
          const FaceStep fs = face_step(c.def, st.face, FaceEvent::ReleaseReceived);
          if (fs.handled && fs.ack_release) {
            robot_step(slot, f, NewcomerEvent::ReleaseAcked, StepKind::ReceiveRelease, s,
                       [&](const NewcomerStep&, Label& label) {
                         SiteState ns = st;
                         ns.face = fs.next;
                         c.b.set_site(s, ns);
                         c.b.emit(label);
                       });
          }
        }
        break;
    }
  }

}

}  // namespace morphcheck::model
