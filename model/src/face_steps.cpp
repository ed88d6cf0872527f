// Steps of the organism: recruiting faces hearing messages, timers, locks,
// the organism info over the bus, and robots starting to recruit.

#include "morphcheck/model/model_limitation.hpp"
#include "step_context.hpp"

namespace morphcheck::model {

namespace {

/// Whether the tree path from r to y passes through x.
bool on_path(const organisms::Tree& t, NodeId r, NodeId y, NodeId x) {
  std::uint32_t above_r = 0;  // r and its ancestors
  for (NodeId a = r; a != organisms::kNoNode; a = t.node(a).parent) above_r |= 1u << a;
  NodeId lca = y;
  while (((above_r >> lca) & 1u) == 0) {
    if (lca == x) return true;  // on the way up from y
    lca = t.node(lca).parent;
  }
  for (NodeId a = r;; a = t.node(a).parent) {  // on the way up from r to the common ancestor
    if (a == x) return true;
    if (a == lca) return false;
  }
}

}  // namespace

void AbstractModel::face_steps(StepContext& c) const {
  // ---- recruiting faces ---------------------------------------------------
  for (int s = 0; s < c.sites; ++s) {
    if (site_inert_[c.d.site_code[s]]) continue;  // closed, or filled and settled: nothing can happen here
    const SiteState& st = site(c.d, s);
    const auto site8 = static_cast<std::uint8_t>(s);
    if (st.in_range_pending) {
      const FaceStep fs = face_step(c.def, st.face, FaceEvent::InRangeReceived);
      SiteState ns = st;
      ns.in_range_pending = false;
      if (fs.handled) ns.face = fs.next;
      c.b.begin();
      c.b.set_site(s, ns);
      c.b.emit(Label{StepKind::ReceiveInRange, site8, sites_[s].recruiter});
    }
    if (c.paper) {
      const FaceStep fs = face_step(c.def, st.face, FaceEvent::TimerExpired);
      if (fs.handled) {
        SiteState ns = st;
        ns.face = fs.next;
        c.b.begin();
        c.b.set_site(s, ns);
        c.b.emit(Label{StepKind::TimerExpires, site8, sites_[s].recruiter});
      }
    }
    // The lock: `paper` acts on an MSG-DockingReady in flight; `hardened` on
    // the repeated one of the robot docking on its reserved face.
    int docking_slot = -1;
    for (int i = 0; i < c.slots && (st.ready_pending || !c.paper); ++i) {
      const FreeRobot& f = free_book_[c.d.free_code[i]];
      if (f.present && f.robot.state == SwarmState::Docking && !f.locked && f.site == s) { docking_slot = i; break; }
    }
    const bool ready_heard = c.paper ? st.ready_pending : docking_slot >= 0;
    if (ready_heard) {
      const FaceStep fs = face_step(c.def, st.face, FaceEvent::DockingReadyReceived);
      if (fs.handled && fs.try_lock) {
        const FaceStep closed = face_step(c.def, st.face, FaceEvent::LockClosed);
        SiteState ns{closed.next, false, false, docking_slot >= 0 ? ChildPhase::AwaitInfo : ChildPhase::Phantom};
        Label label{StepKind::ReceiveDockingReady, site8, sites_[s].recruiter};
        label.phantom = docking_slot < 0;
        if (c.def.strategy == Strategy::SingleEntry && sites_[s].child != organisms::kNoNode) {
          // The newcomer's ID is a fixed function of its node in this model;
          // a run that would hand it another ID is beyond what it represents.
          const int count_after = organism_count(c.d) + 1;
          const NodeId id = id_from_info(c.def, plan_, info_for_child(count_after));
          if ((c.d.out_of_sync >> sites_[s].recruiter) & 1u || id != node_identity_[sites_[s].child]) {
            throw ModelLimitation("a newcomer would take an ID that differs from the one its node gets in the "
                                  "fault-free order; the abstract model does not represent such runs");
          }
        }
        auto emit_lock = [&](std::uint8_t lost_link, NodeId cut_from) {
          c.b.begin();
          c.b.set_site(s, ns);
          if (docking_slot >= 0) {
            FreeRobot locked = free_book_[c.d.free_code[docking_slot]];
            locked.locked = true;
            c.b.set_free(docking_slot, locked);
          }
          if (lost_link != 0) {
            const organisms::Tree& t = instance_.target;
            for (NodeId y = 0; y < t.size(); ++y) {
              if (y != sites_[s].recruiter && node_present(c.d, y) && on_path(t, sites_[s].recruiter, y, cut_from)) {
                c.b.mark_out_of_sync(y);
              }
            }
          }
          Label l = label;
          l.lost_link = lost_link;
          c.b.emit(l);
        };
        emit_lock(0, 0);
        if (!sync_fields_.empty()) {
          // MSG-NewRobotAttached lost on the link into node x cuts off x's side.
          for (NodeId x = 0; x < instance_.target.size(); ++x) {
            if (x != sites_[s].recruiter && node_present(c.d, x)) emit_lock(static_cast<std::uint8_t>(x + 1), x);
          }
        }
        if (c.faults.dock_fail && c.paper) {
          // The lock does not close: `paper` has used up its MSG-DockingReady.
          SiteState failed = st;
          failed.ready_pending = false;
          c.b.begin();
          c.b.set_site(s, failed);
          Label l = label;
          l.lock_closed = false;
          l.phantom = false;
          c.b.emit(l);
        }
        // (`hardened` retries on the next copy: a failed lock changes nothing.)
      }
    }
    // The organism info handed over the bus, once the newcomer is in.
    if (st.face.status == FaceStatus::Filled && st.child == ChildPhase::AwaitInfo) {
      bool joined = true;
      for (int i = 0; i < c.slots; ++i) {
        const FreeRobot& f = free_book_[c.d.free_code[i]];
        if (f.present && f.locked && f.site == s) joined = false;
      }
      const NodeId child = sites_[s].child;
      if (joined && child != organisms::kNoNode) {
        c.b.begin();
        SiteState ns = st;
        ns.child = ChildPhase::Informed;
        c.b.set_site(s, ns);
        if (c.def.strategy == Strategy::MultipleEntries) {
          // Algorithm 4 lines 1-8: with its sequence the robot opens its faces.
          for (int t : faces_of_node_[child]) {
            const FaceStep fs = face_step(c.def, site(c.d, t).face, FaceEvent::Open);
            if (fs.handled) c.b.set_site(t, SiteState{fs.next, false, false, ChildPhase::None});
          }
        }
        c.b.emit(Label{StepKind::ReceiveInfo, static_cast<std::uint8_t>(s), child});
        if (c.paper && c.faults.bus_loss) {
          c.b.begin();
          SiteState lost = st;
          lost.child = ChildPhase::InfoLost;
          c.b.set_site(s, lost);
          Label l{StepKind::ReceiveInfo, static_cast<std::uint8_t>(s), child};
          l.delivered = false;
          c.b.emit(l);
        }
      }
    }
  }

}

void AbstractModel::recruitment_starts(StepContext& c) const {
  // ---- organism robots starting recruitment --------------------------------
  if (c.def.strategy == Strategy::MultipleEntries) {
    // The seed holds the whole sequence from the start (model.md §6, step 0).
    const auto& faces = faces_of_node_[0];
    bool all_closed = !faces.empty();
    for (int t : faces) all_closed = all_closed && site(c.d, t).face.status == FaceStatus::Closed;
    if (all_closed) {
      c.b.begin();
      for (int t : faces) c.b.set_site(t, SiteState{face_step(c.def, site(c.d, t).face, FaceEvent::Open).next, false, false, ChildPhase::None});
      c.b.emit(Label{StepKind::StartRecruitment, static_cast<std::uint8_t>(faces.front()), 0});
    }
  } else {
    const int count = organism_count(c.d);
    for (NodeId robot = 0; robot < instance_.target.size(); ++robot) {
      const bool informed = robot == 0 || (node_site_[robot] >= 0 && site(c.d, node_site_[robot]).child == ChildPhase::Informed);
      if (!informed || ((c.d.out_of_sync >> robot) & 1u)) continue;
      bool any = false;
      int first = 0;
      for (Side side : due_faces(c.def, plan_, node_identity_[robot], count)) {
        const int t = find_site(robot, side);
        if (t < 0) continue;
        const FaceStep fs = face_step(c.def, site(c.d, t).face, FaceEvent::Open);
        if (!fs.handled) continue;
        if (!any) { c.b.begin(); first = t; }
        any = true;
        c.b.set_site(t, SiteState{fs.next, false, false, ChildPhase::None});
      }
      if (any) c.b.emit(Label{StepKind::StartRecruitment, static_cast<std::uint8_t>(first), robot});
    }
  }
}

}  // namespace morphcheck::model
