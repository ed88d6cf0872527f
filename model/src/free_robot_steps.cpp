// Steps of the free robots: each distinct local state once, since robots
// in one state are interchangeable. The world decides which sensor events
// a robot can have (occlusion, blocking, range); the core decides what the
// robot does with them.

#include "step_context.hpp"

namespace morphcheck::model {

namespace {

/// Where the state keeps a copy of message m in flight to a face; throws for
/// a message the model has no channel record for.
bool SiteState::*in_flight_record(Message m) {
  switch (m) {
    case Message::InRange: return &SiteState::in_range_pending;
    case Message::DockingReady: return &SiteState::ready_pending;
    default:
      throw std::logic_error(fmt::format("the core sent {} as a one-shot, and the model has no channel record for it",
                                         wire_name(m)));
  }
}

bool repeated(const Repeats& r, Message m) {
  return (m == Message::Expelling && r.expelling) || (m == Message::InRange && r.in_range) ||
         (m == Message::DockingReady && r.docking_ready) || (m == Message::Release && r.release);
}

/// The message the core's step sent that the robot does not go on
/// repeating: a one-shot (None if it sent nothing, or repeats what it sent).
Message one_shot(const ProtocolDef& def, const NewcomerStep& step) {
  if (step.sent == Message::None || repeated(newcomer_repeats(def, step.next), step.sent)) return Message::None;
  return step.sent;
}

/// The record for the last copy of a message the robot repeated before the
/// step and stops repeating as it leaves its state, when the face would
/// still act on it: MSG-InRange to a recruiting face, MSG-DockingReady to a
/// reserved one (a copy of an earlier grant carries its token and is
/// ignored, so it is not modelled). nullptr: none.
bool SiteState::*stale_copy_record(const ProtocolDef& def, const Newcomer& before, const NewcomerStep& step,
                                   const Face& face) {
  if (step.joins_organism || step.next.state == before.state) return nullptr;
  const Repeats was = newcomer_repeats(def, before), now = newcomer_repeats(def, step.next);
  if (was.in_range && !now.in_range && recruiting(face)) return &SiteState::in_range_pending;
  if (was.docking_ready && !now.docking_ready && face.status == FaceStatus::Reserved) return &SiteState::ready_pending;
  return nullptr;
}

}  // namespace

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
  // What a step puts on the channel is the core's output (NewcomerStep::sent,
  // newcomer_repeats). A message the robot repeats in its next state needs
  // no record: the repeated step is the channel. Any other is a one-shot,
  // in flight to the face for a later step to receive, maybe also heard on a
  // neighbouring face (crosstalk), or lost. A repeated message the robot
  // stops sending as it leaves its state may leave one copy in flight
  // (the same rules as one-shot messages).
  auto carried = [&](const FreeRobot& f, int s) {
    return [&, s](const NewcomerStep& step, Label& label, auto&& start) {
      const SiteState& st = site(c.d, s);
      if (const Message sent = one_shot(c.def, step); sent != Message::None) {
        bool SiteState::*pending = in_flight_record(sent);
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
        if (c.faults.loses(sent)) {
          start();
          Label l = label;
          l.delivered = false;
          c.b.emit(l);
        }
        return;
      }
      c.b.emit(label);
      bool SiteState::*stale = stale_copy_record(c.def, f.robot, step, st.face);
      if (stale == nullptr || st.*stale) return;
      start();
      SiteState ns = st;
      ns.*stale = true;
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
    // What the robot keeps repeating, as the core says: the steps that hear it.
    const Repeats repeats = newcomer_repeats(c.def, f.robot);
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
            robot_step(slot, f, NewcomerEvent::HeardRecruitment, StepKind::HearRecruitment, t, carried(f, t));
          }
        }
        break;
      case SwarmState::LocateBeacon: {
        // A collision with another robot heading the same way, or no
        // MSG-Recruitment: it stopped, the site closed, or (ir-loss) every
        // copy was lost until the robot gave up.
        const bool gone = !recruits(st.face) || !c.is_open(s) || c.heading[s] >= 2;
        if (gone || c.faults.loses(Message::Recruitment)) {
          // Given up only because the copies were lost: a fault (label.delivered false).
          robot_step(slot, f, NewcomerEvent::RecruitmentGone, StepKind::LeaveLocate, s,
                     [&](const NewcomerStep& step, Label& label, auto&& start) {
                       label.delivered = gone;
                       carried(f, s)(step, label, start);
                     });
        }
        if (st.face.beacon && c.is_open(s) && !c.is_obstructed(s)) {
          robot_step(slot, f, NewcomerEvent::BeaconSeen, StepKind::SeeBeacon, s, carried(f, s));
        }
        if (c.faults.stall) robot_step(slot, f, NewcomerEvent::Stalled, StepKind::Stall, s, carried(f, s));
        break;
      }
      case SwarmState::Alignment: {
        const auto leave = carried(f, s);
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
        if (repeats.in_range) {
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
          robot_step(slot, f, NewcomerEvent::Aligned, StepKind::Align, s, carried(f, s));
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
          robot_step(slot, f, NewcomerEvent::Stalled, StepKind::Stall, s, carried(f, s));
        }
        // The controller's stuck-docking give-up: the core's Stalled, as the
        // controller feeds it, under its own rule name (not a fault).
        if (c.may_give_up_docking(st)) {
          robot_step(slot, f, NewcomerEvent::Stalled, StepKind::GiveUp, s, carried(f, s));
        }
        if (repeats.docking_ready) ignored_crosstalk(slot, s, Message::DockingReady);
        die();
        break;
      case SwarmState::Recover:
        if (f.locked) {
          // Latched while it backs off: the core decides whether it joins.
          robot_step(slot, f, NewcomerEvent::LockSensed, StepKind::SenseLock, s, joined(slot));
          die();
          break;
        }
        // The core recovers only a robot that is not telling its recruiter it gave up.
        robot_step(slot, f, NewcomerEvent::Recovered, StepKind::Recover, 0, carried(f, 0));
        if (repeats.release) {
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
