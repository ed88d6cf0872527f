// Steps of the recruiting faces: messages in flight reaching them, timers,
// the repeated messages of robots at them, and the organism information
// reaching a newly docked robot. What each face does is the recruiter's
// organism_step; locks are in organism_steps.cpp.

#include "step_context.hpp"

namespace morphcheck::model {

void AbstractModel::face_steps(StepContext& c) const {
  for (int s = 0; s < c.sites; ++s) {
    if (site_inert_[c.d.site_code[s]]) continue;  // closed, or filled and settled: nothing can happen here
    const SiteState& st = site(c.d, s);
    const auto site8 = static_cast<std::uint8_t>(s);
    const NodeId recruiter = sites_[s].recruiter;

    // A face event whose only effect is on the face; a lock goes to lock_steps.
    // For these events the organism robot's step is its face's step (only
    // a closing lock reaches the rest of the robot), so the face's core
    // function is asked directly: the search asks it millions of times.
    auto face_only = [&](FaceEvent ev, FaceInput in, SiteState base, const Label& label) {
      const FaceStep& fs = tabulated_face_step(st.face, ev, in);
      if (fs.handled && fs.try_lock) {
        lock_steps(c, s, base, ev, in, label);
        return;
      }
      if (fs.handled) base.face = fs.next;
      if (base == st) return;  // heard and ignored: nothing consumed, nothing changed
      c.b.begin();
      if (fs.handled && c.b.recording()) c.note_face(s, ev, in, c.face_event(s, ev, in));
      c.b.set_site(s, base);
      c.b.emit(label);
    };

    // A copy of MSG-InRange in flight: paper's one-shot, or a hardened
    // robot's stale copy (its sender has left: it is nobody's grant).
    if (st.in_range_pending) {
      SiteState base = st;
      base.in_range_pending = false;
      face_only(FaceEvent::InRangeReceived, FaceInput{true, false}, base, Label{StepKind::ReceiveInRange, site8, recruiter});
    }
    if (c.paper) {
      face_only(FaceEvent::TimerExpired, {}, st, Label{StepKind::TimerExpires, site8, recruiter});
    } else if (st.face.status == FaceStatus::Reserved && !c.grantee[s]) {
      // The grant lapses only when the grantee has gone silent: its repeated
      // messages restart T_g far more often than T_g runs out.
      SiteState base = st;
      base.ready_pending = false;
      face_only(FaceEvent::GrantTimeout, {}, base, Label{StepKind::GrantTimeout, site8, recruiter});
    }
    // MSG-DockingReady: a copy in flight (paper's one-shot, a crosstalk copy,
    // a hardened grantee's stale copy), or the repeated one of a hardened
    // grantee docking now. The face's proximity sensors tell whether a robot
    // holds the docking position.
    const bool in_position = c.pose_slot[s] >= 0;
    Label ready{StepKind::ReceiveDockingReady, site8, recruiter};
    ready.in_position = in_position;
    if (st.ready_pending) {
      SiteState base = st;
      base.ready_pending = false;
      face_only(FaceEvent::DockingReadyReceived, FaceInput{in_position, false}, base, ready);
    }
    if (c.pose_slot[s] >= 0) {
      const FreeRobot& f = free_book_[c.d.free_code[c.pose_slot[s]]];
      if (newcomer_repeats(c.def, f.robot).docking_ready && !f.dead) {
        face_only(FaceEvent::DockingReadyReceived, FaceInput{true, true}, st, ready);
        if (c.faults.loses(Message::DockingReady)) {
          Label l{StepKind::CopyLost, site8, c.d.free_code[c.pose_slot[s]]};
          l.delivered = false;
          l.message = Message::DockingReady;
          c.b.emit_unchanged(l);
        }
      }
    }
    // The organism info handed over the bus, once the newcomer has noticed
    // its lock and is in organism mode.
    if (st.face.status == FaceStatus::Filled && st.child == ChildPhase::AwaitInfo) {
      const NodeId child = sites_[s].child;
      if (child != organisms::kNoNode && c.in_organism(child)) {
        OrganismInput in;
        in.event = OrganismEvent::InfoReceived;
        const bool single = c.def.strategy == Strategy::SingleEntry;
        if (single) {
          in.handover.info = info_for_child(node_handover_count_[child]);
        } else {
          in.handover.sequence = node_sequence_[child];
        }
        const OrganismRobot before = c.robot(child);
        OrganismStep os = organism_step(c.def, plan_, before, in);
        Label info{StepKind::ReceiveInfo, site8, child};
        if (os.handled) {
          c.b.begin();
          c.note_robot(child, in, os, std::string(in.handover.sequence));
          if (single) {
            // The MSG-NewRobotAttached copies that queued behind the info on
            // the bus (robots that docked meanwhile), unless a lost copy
            // left this robot behind. Each is the one the parent passed on
            // when one of them docked: hardened, it carries the organism's
            // count then, one more than the copy before.
            const int queued = c.count - static_cast<int>((c.d.out_of_sync >> child) & 1u) - os.next.count;
            OrganismInput nra;
            nra.event = OrganismEvent::NewRobotAttached;
            nra.from_parent = true;
            for (int k = 0; k < queued; ++k) {
              if (c.def.variant == Variant::Hardened) nra.attached_count = os.next.count + 1;
              os = organism_step(c.def, plan_, os.next, nra);
              if (!os.handled) throw std::logic_error("the core refused a MSG-NewRobotAttached queued behind the organism info");
              c.note_robot(child, nra, os);
            }
          }
          SiteState ns = st;
          ns.child = ChildPhase::Informed;
          c.b.set_site(s, ns);
          store_organism_robot(c, child, before, os.next);
          c.b.emit(info);
        }
        if (c.faults.bus_loss) {
          info.delivered = false;
          if (c.paper) {
            c.b.begin();
            SiteState lost = st;
            lost.child = ChildPhase::InfoLost;
            c.b.set_site(s, lost);
            c.b.emit(info);
          } else {
            // Hardened retransmits it until the newcomer acknowledges it.
            info.kind = StepKind::CopyLost;
            info.message = Message::OrganismInfo;
            c.b.emit_unchanged(info);
          }
        }
      }
    }
  }
}

}  // namespace morphcheck::model
