// Steps of the free robots: each distinct local state once, since robots
// in one state are interchangeable. The world decides which sensor events
// a robot can have (occlusion, blocking, range); the core decides what the
// robot does with them.

#include "step_context.hpp"

namespace morphcheck::model {

FreeRobot AbstractModel::free_robot_after(const FreeRobot& f, const Newcomer& next, NewcomerEvent event, int site) const {
  Spot spot = Spot::Away;
  switch (event) {
    case NewcomerEvent::BeaconSeen: spot = Spot::Approach; break;
    case NewcomerEvent::Aligned: spot = Spot::DockingPosition; break;
    case NewcomerEvent::Stalled: spot = world_.spot_after_stall(f.spot); break;  // it keeps its cell until recovered
    case NewcomerEvent::Granted:
    case NewcomerEvent::ReleaseAcked: spot = f.spot; break;
    default: break;
  }
  return FreeRobot{true, next, static_cast<std::uint8_t>(site), spot, false, false};
}

void AbstractModel::free_robot_steps(StepContext& c) const {
  // Runs the core's step for one robot and event and builds the successor's
  // free-robot record; `extra` writes whatever else the step changes and
  // emits it (several times, for nondeterministic outcomes).
  auto robot_step = [&](int slot, const FreeRobot& f, NewcomerEvent ev, StepKind kind, int site, auto&& extra) {
    const NewcomerStep step = newcomer_step(c.def, f.robot, ev);
    if (!step.handled) return;
    const FreeRobot next = free_robot_after(f, step.next, ev, site);
    auto start = [&, slot] {
      c.b.begin();
      c.b.set_actor(slot);
      if (!step.joins_organism) c.b.set_free(slot, next);
      if (c.b.recording()) {
        c.b.note_free(c.d.free_code[slot], RobotEvent::of(ev),
                      step.joins_organism ? describe(newly_docked_robot(), c.def.strategy) : describe(step.next));
      }
    };
    start();
    Label label{kind, static_cast<std::uint8_t>(site), c.d.free_code[slot]};
    extra(step, label, start);
  };
  auto plain = [&](const NewcomerStep&, Label& label, auto&&) { c.b.emit(label); };
  auto lost_copy = [&](int slot, int s, Message kind) {
    if (!c.faults.loses(kind)) return;
    Label l{StepKind::CopyLost, static_cast<std::uint8_t>(s), c.d.free_code[slot]};
    l.delivered = false;
    l.message = kind;
    c.b.emit_unchanged(l);
  };
  // Hardened: copies of a repeated message heard on a neighbouring face carry
  // their face, and that face ignores them.
  auto ignored_crosstalk = [&](int slot, int s, Message kind) {
    for (Side side : c.crosstalk_faces(s)) {
      Label l{StepKind::CopyLost, static_cast<std::uint8_t>(s), c.d.free_code[slot]};
      l.message = kind;
      l.crosstalk = true;
      l.crosstalk_site = static_cast<std::uint8_t>(face_site(sites_[s].recruiter, side));
      c.b.emit_unchanged(l);
    }
  };
  // `paper`'s one-shot messages (MSG-InRange, MSG-DockingReady) are in
  // flight to the face for a later step to receive, maybe also heard on a
  // neighbouring face (crosstalk), or lost; `hardened` repeats them, so they
  // need no record while the sender repeats.
  auto send_one_shot = [&](int s, bool SiteState::*pending, Message kind) {
    return [&, s, pending, kind](const NewcomerStep&, Label& label, auto&& start) {
      if (!c.paper) { c.b.emit(label); return; }
      auto put = [&](int t) {
        SiteState ns = c.b.site(t);
        if (ns.face.status == FaceStatus::Filled) return;
        ns.*pending = true;
        c.b.set_site(t, ns);
      };
      put(s);
      c.b.emit(label);
      for (Side side : c.crosstalk_faces(s)) {
        const int t = face_site(sites_[s].recruiter, side);
        start();
        put(s);
        put(t);
        Label l = label;
        l.crosstalk = true;
        l.crosstalk_site = static_cast<std::uint8_t>(t);
        c.b.emit(l);
      }
      if (c.faults.loses(kind)) {
        start();
        Label l = label;
        l.delivered = false;
        c.b.emit(l);
      }
    };
  };
  // Hardened: a robot that stops repeating a message may leave one copy in
  // flight (model.md: the same rules as the paper's one-shot messages).
  auto with_stale_copy = [&](int s, bool SiteState::*pending, bool applies) {
    return [&, s, pending, applies](const NewcomerStep&, Label& label, auto&& start) {
      c.b.emit(label);
      const SiteState& st = site(c.d, s);
      if (!applies || st.*pending) return;
      start();
      SiteState ns = st;
      ns.*pending = true;
      c.b.set_site(s, ns);
      Label l = label;
      l.stale = true;
      c.b.emit(l);
    };
  };
  auto joined = [&](int slot) {
    return [&, slot](const NewcomerStep&, Label& label, auto&&) {
      c.b.clear_free(slot);
      // Another robot joins from outside while the shape is unfinished.
      if (!finished(c.d)) c.b.add_free(flocking_code_);
      c.b.emit(label);
    };
  };

  for (int slot = 0; slot < c.slots; ++slot) {
    const std::uint16_t code = c.d.free_code[slot];
    if (code == 0 || (slot > 0 && code == c.d.free_code[slot - 1])) continue;  // robots in one state are interchangeable
    const FreeRobot& f = free_book_[code];
    if (f.dead) continue;
    const int s = f.site;
    const SiteState& st = site(c.d, s);
    const bool hardened = !c.paper;
    // Death: the robot stops where it stands, and another joins the swarm.
    auto die = [&] {
      if (!c.faults.death || c.anyone_dead || (f.spot == Spot::Away) ||
          (!c.world.has_bodies() && f.robot.state != SwarmState::Docking)) {
        return;  // far away, or (permissive) without a body: death would change nothing
      }
      c.b.begin();
      c.b.set_actor(slot);
      FreeRobot body = f;
      body.dead = true;
      body.robot.releasing = false;
      c.b.set_free(slot, body);
      if (!finished(c.d)) c.b.add_free(flocking_code_);
      c.b.emit(Label{StepKind::Die, static_cast<std::uint8_t>(s), code});
    };
    switch (f.robot.state) {
      case SwarmState::Flocking:
        for (int t = 0; t < c.sites; ++t) {
          if (recruits(site(c.d, t).face) && c.is_open(t)) {
            robot_step(slot, f, NewcomerEvent::HeardRecruitment, StepKind::HearRecruitment, t, plain);
          }
        }
        break;
      case SwarmState::LocateBeacon: {
        // A collision with another robot heading the same way, or no
        // MSG-Recruitment: it stopped, the site closed, or (ir-loss) every
        // copy was lost until the robot gave up.
        if (!recruits(st.face) || !c.is_open(s) || c.heading[s] >= 2 || c.faults.loses(Message::Recruitment)) {
          robot_step(slot, f, NewcomerEvent::RecruitmentGone, StepKind::LeaveLocate, s, plain);
        }
        if (st.face.beacon && c.is_open(s) && !c.is_obstructed(s)) {
          robot_step(slot, f, NewcomerEvent::BeaconSeen, StepKind::SeeBeacon, s,
                     send_one_shot(s, &SiteState::in_range_pending, Message::InRange));
        }
        if (c.faults.stall) robot_step(slot, f, NewcomerEvent::Stalled, StepKind::Stall, s, plain);
        break;
      }
      case SwarmState::Alignment: {
        const bool leaves_stale_in_range = hardened && !f.robot.granted && recruiting(st.face);
        const auto leave = with_stale_copy(s, &SiteState::in_range_pending, leaves_stale_in_range);
        // Occlusion and blocking: a body in the docking position, or a
        // foreign body in the way, hides the beacon (table 2, #7).
        if (!st.face.beacon || c.is_obstructed(s)) robot_step(slot, f, NewcomerEvent::BeaconLost, StepKind::LoseBeacon, s, leave);
        // `paper`: a competitor aligning at the same face repeats MSG-Expelling;
        // `hardened`: a reserved face repeats it to all but its grantee.
        const bool expelling = c.paper ? c.aligning[s] >= 2 : expels(c.def, st.face);
        if (expelling) {
          robot_step(slot, f, NewcomerEvent::HeardExpelling, StepKind::HearExpelling, s, leave);
          lost_copy(slot, s, Message::Expelling);
        }
        if (hardened && !f.robot.granted) {
          // The recruiter hears the repeated MSG-InRange: the first reserves
          // the face; a face reserved for a grantee nobody here knows to be
          // granted (its MSG-Grant was lost) grants again.
          const FaceInput heard{true, !c.grantee[s]};
          const OrganismStep os = c.face_event(s, FaceEvent::InRangeReceived, heard);
          if (os.handled && os.face.grant) {
            SiteState ns = st;
            ns.face = os.face.next;
            robot_step(slot, f, NewcomerEvent::Granted, StepKind::Grant, s, [&](const NewcomerStep&, Label& label, auto&&) {
              c.note_face(s, FaceEvent::InRangeReceived, heard, os);
              c.b.set_site(s, ns);
              c.b.emit(label);
              if (!c.faults.loses(Message::Grant)) return;
              Label l = label;
              l.delivered = false;
              if (ns == st) {
                l.kind = StepKind::CopyLost;
                l.message = Message::Grant;
                c.b.emit_unchanged(l);
              } else {
                c.b.begin();
                c.note_face(s, FaceEvent::InRangeReceived, heard, os);
                c.b.set_site(s, ns);
                c.b.emit(l);
              }
            });
          }
          lost_copy(slot, s, Message::InRange);
          ignored_crosstalk(slot, s, Message::InRange);
        }
        if (st.face.beacon && !c.is_obstructed(s)) {
          robot_step(slot, f, NewcomerEvent::Aligned, StepKind::Align, s,
                     send_one_shot(s, &SiteState::ready_pending, Message::DockingReady));
        }
        if (c.may_stall_aligning(s)) robot_step(slot, f, NewcomerEvent::Stalled, StepKind::Stall, s, leave);
        die();
        break;
      }
      case SwarmState::Docking:
        if (f.locked) {
          robot_step(slot, f, NewcomerEvent::LockSensed, StepKind::SenseLock, s, joined(slot));
          break;
        }
        if (c.may_stall_docking(s)) {
          robot_step(slot, f, NewcomerEvent::Stalled, StepKind::Stall, s,
                     with_stale_copy(s, &SiteState::ready_pending, hardened && st.face.status == FaceStatus::Reserved));
        }
        if (hardened) ignored_crosstalk(slot, s, Message::DockingReady);
        die();
        break;
      case SwarmState::Recover:
        if (f.locked) {
          // Latched while it backs off: the core decides whether it joins.
          robot_step(slot, f, NewcomerEvent::LockSensed, StepKind::SenseLock, s, joined(slot));
          die();
          break;
        }
        if (!f.robot.releasing) {
          robot_step(slot, f, NewcomerEvent::Recovered, StepKind::Recover, 0, plain);
        } else {
          const FaceInput heard{true, st.face.status == FaceStatus::Reserved && !c.grantee[s]};
          const OrganismStep os = c.face_event(s, FaceEvent::ReleaseReceived, heard);
          if (os.handled && os.face.ack_release) {
            SiteState ns = st;
            ns.face = os.face.next;
            if (ns.face.status != FaceStatus::Reserved) ns.ready_pending = false;  // the grant's stale copies are void
            robot_step(slot, f, NewcomerEvent::ReleaseAcked, StepKind::ReceiveRelease, s,
                       [&](const NewcomerStep&, Label& label, auto&&) {
                         c.note_face(s, FaceEvent::ReleaseReceived, heard, os);
                         c.b.set_site(s, ns);
                         c.b.emit(label);
                       });
            lost_copy(slot, s, Message::Release);
            ignored_crosstalk(slot, s, Message::Release);
          }
        }
        die();
        break;
    }
  }
}

}  // namespace morphcheck::model
