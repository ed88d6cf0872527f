// The transition relation of the abstract model. Each transition asks the
// protocol core what the robot or face does with one event; this file only
// decides which events the environment can offer in a state (physics, IR
// reach, message loss) and writes the outcome back into a state vector.

#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/model/model_limitation.hpp"

namespace morphcheck::model {

/// Builds one successor at a time from a decoded state.
class SuccessorBuilder {
 public:
  SuccessorBuilder(const AbstractModel& m, const Decoded& d, SuccessorSink& sink) : m_(m), d_(d), sink_(sink) {}

  void begin() {
    words_ = d_.words;
    free_ = d_.free_code;
    sync_ = d_.out_of_sync;
    free_touched_ = false;
  }
  void set_site(int s, const SiteState& st) { StateCodec::set(words_.data(), m_.site_fields_[s], m_.site_code(st)); }
  void set_free(int slot, const FreeRobot& f) { free_[slot] = m_.free_code(f); free_touched_ = true; }
  void clear_free(int slot) { free_[slot] = 0; free_touched_ = true; }
  void add_free(const FreeRobot& f) {
    free_touched_ = true;
    for (int k = 0; k < m_.free_slots(); ++k) {
      if (free_[k] == 0) { free_[k] = m_.free_code(f); return; }
    }
  }
  void mark_out_of_sync(NodeId node) { sync_ |= 1u << node; }
  void emit(const Label& label) {
    if (free_touched_) {
      // Keep the multiset canonical: codes sorted, largest first.
      const int k = m_.free_slots();
      for (int i = 1; i < k; ++i) {  // insertion sort: K is at most 8
        const std::uint16_t v = free_[i];
        int j = i;
        for (; j > 0 && free_[j - 1] < v; --j) free_[j] = free_[j - 1];
        free_[j] = v;
      }
      for (int i = 0; i < k; ++i) StateCodec::set(words_.data(), m_.free_fields_[i], free_[i]);
    }
    if (sync_ != d_.out_of_sync) {
      for (std::size_t i = 0; i < m_.sync_fields_.size(); ++i) {
        StateCodec::set(words_.data(), m_.sync_fields_[i], (sync_ >> i) & 1u);
      }
    }
    sink_(words_.data(), label);
  }

 private:
  const AbstractModel& m_;
  const Decoded& d_;
  SuccessorSink& sink_;
  StateWords words_{};
  std::array<std::uint16_t, kMaxFreeRobots> free_{};
  std::uint32_t sync_ = 0;
  bool free_touched_ = false;
};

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

void AbstractModel::successors(const Decoded& d, std::uint64_t open, SuccessorSink& sink) const {
  if (complete(d) || off_target(d)) return;
  const ProtocolDef& def = instance_.protocol;
  const bool paper = def.variant == Variant::Paper;
  const FaultSet& faults = instance_.faults;
  const int nsites = static_cast<int>(sites_.size());
  const int k = free_slots();
  SuccessorBuilder b(*this, d, sink);

  // Who is near each face: robots heading for it, and robots close enough
  // to jostle (aligning or docking). Physical exclusion shows as stalls.
  std::array<int, kMaxSites> heading{};
  std::array<int, kMaxSites> close{};
  std::array<int, kMaxSites> aligning{};
  for (int i = 0; i < k; ++i) {
    const FreeRobot& f = free_book_[d.free_code[i]];
    if (!f.present || !has_site(f.robot) || f.locked || f.robot.state == SwarmState::Recover) continue;
    ++heading[f.site];
    if (f.robot.state != SwarmState::LocateBeacon) ++close[f.site];
    if (f.robot.state == SwarmState::Alignment) ++aligning[f.site];
  }
  auto is_open = [&](int s) { return ((open >> s) & 1u) != 0; };
  auto may_stall = [&](int s) { return faults.stall || (instance_.jostling && close[s] >= 2); };

  auto robot_step = [&](int slot, const FreeRobot& f, NewcomerEvent ev, StepKind kind, int site,
                        auto&& extra) {
    const NewcomerStep step = newcomer_step(def, f.robot, ev);
    if (!step.handled) return;
    b.begin();
    if (!step.joins_organism) b.set_free(slot, FreeRobot{true, step.next, static_cast<std::uint8_t>(site), false});
    Label label{kind, static_cast<std::uint8_t>(site), d.free_code[slot]};
    extra(step, label);
  };
  auto plain = [&](const NewcomerStep&, Label& label) { b.emit(label); };
  // `paper`'s one-shot messages (MSG-InRange, MSG-DockingReady) are either in
  // flight to the face, for a later step to receive, or lost; `hardened`
  // repeats them, so they need no record.
  auto send_one_shot = [&](int slot, int s, bool SiteState::*pending, Message kind) {
    return [&, slot, s, pending, kind](const NewcomerStep& step, Label& label) {
      const SiteState& st = site(d, s);
      if (!paper) { b.emit(label); return; }
      if (st.face.status != FaceStatus::Filled) {
        SiteState ns = st;
        ns.*pending = true;
        b.set_site(s, ns);
      }
      b.emit(label);
      if (faults.loses(kind)) {
        b.begin();
        b.set_free(slot, FreeRobot{true, step.next, static_cast<std::uint8_t>(s), false});
        label.delivered = false;
        b.emit(label);
      }
    };
  };

  // ---- free robots --------------------------------------------------------
  for (int slot = 0; slot < k; ++slot) {
    const std::uint16_t code = d.free_code[slot];
    if (code == 0 || (slot > 0 && code == d.free_code[slot - 1])) continue;  // robots in one state are interchangeable
    const FreeRobot& f = free_book_[code];
    const int s = f.site;
    switch (f.robot.state) {
      case SwarmState::Flocking:
        for (int t = 0; t < nsites; ++t) {
          if (recruits(site(d, t).face) && is_open(t)) {
            robot_step(slot, f, NewcomerEvent::HeardRecruitment, StepKind::HearRecruitment, t, plain);
          }
        }
        break;
      case SwarmState::LocateBeacon: {
        const SiteState& st = site(d, s);
        if (!recruits(st.face) || !is_open(s) || heading[s] >= 2) {
          robot_step(slot, f, NewcomerEvent::RecruitmentGone, StepKind::LeaveLocate, s, plain);
        }
        if (st.face.beacon && is_open(s)) {
          robot_step(slot, f, NewcomerEvent::BeaconSeen, StepKind::SeeBeacon, s,
                     send_one_shot(slot, s, &SiteState::in_range_pending, Message::InRange));
        }
        if (faults.stall) robot_step(slot, f, NewcomerEvent::Stalled, StepKind::Stall, s, plain);
        break;
      }
      case SwarmState::Alignment: {
        const SiteState& st = site(d, s);
        if (!st.face.beacon) robot_step(slot, f, NewcomerEvent::BeaconLost, StepKind::LoseBeacon, s, plain);
        // `paper`: a competitor aligning at the same face repeats MSG-Expelling;
        // `hardened`: the recruiter expels robots it did not grant the face to.
        const bool expelled = paper ? aligning[s] >= 2 : (st.face.status == FaceStatus::Reserved && !f.robot.granted);
        if (expelled) robot_step(slot, f, NewcomerEvent::HeardExpelling, StepKind::HearExpelling, s, plain);
        if (!paper && !f.robot.granted) {
          const FaceStep fs = face_step(def, st.face, FaceEvent::InRangeReceived);
          if (fs.handled && fs.grant) {
            robot_step(slot, f, NewcomerEvent::Granted, StepKind::Grant, s, [&](const NewcomerStep&, Label& label) {
              SiteState ns = st;
              ns.face = fs.next;
              b.set_site(s, ns);
              b.emit(label);
            });
          }
        }
        if (st.face.beacon) {
          robot_step(slot, f, NewcomerEvent::Aligned, StepKind::Align, s,
                     send_one_shot(slot, s, &SiteState::ready_pending, Message::DockingReady));
        }
        if (may_stall(s)) robot_step(slot, f, NewcomerEvent::Stalled, StepKind::Stall, s, plain);
        break;
      }
      case SwarmState::Docking:
        if (f.locked) {
          robot_step(slot, f, NewcomerEvent::LockSensed, StepKind::SenseLock, s, [&](const NewcomerStep&, Label& label) {
            b.clear_free(slot);
            // Another robot joins from outside while the shape is unfinished.
            if (!finished(d)) b.add_free(free_book_[flocking_code_]);
            b.emit(label);
          });
          break;
        }
        if (may_stall(s)) robot_step(slot, f, NewcomerEvent::Stalled, StepKind::Stall, s, plain);
        break;
      case SwarmState::Recover:
        if (!f.robot.releasing) {
          robot_step(slot, f, NewcomerEvent::Recovered, StepKind::Recover, 0, plain);
        } else {
          const SiteState& st = site(d, s);
          const FaceStep fs = face_step(def, st.face, FaceEvent::ReleaseReceived);
          if (fs.handled && fs.ack_release) {
            robot_step(slot, f, NewcomerEvent::ReleaseAcked, StepKind::ReceiveRelease, s,
                       [&](const NewcomerStep&, Label& label) {
                         SiteState ns = st;
                         ns.face = fs.next;
                         b.set_site(s, ns);
                         b.emit(label);
                       });
          }
        }
        break;
    }
  }

  // ---- recruiting faces ---------------------------------------------------
  for (int s = 0; s < nsites; ++s) {
    if (site_inert_[d.site_code[s]]) continue;  // closed, or filled and settled: nothing can happen here
    const SiteState& st = site(d, s);
    const auto site8 = static_cast<std::uint8_t>(s);
    if (st.in_range_pending) {
      const FaceStep fs = face_step(def, st.face, FaceEvent::InRangeReceived);
      SiteState ns = st;
      ns.in_range_pending = false;
      if (fs.handled) ns.face = fs.next;
      b.begin();
      b.set_site(s, ns);
      b.emit(Label{StepKind::ReceiveInRange, site8, sites_[s].recruiter});
    }
    if (paper) {
      const FaceStep fs = face_step(def, st.face, FaceEvent::TimerExpired);
      if (fs.handled) {
        SiteState ns = st;
        ns.face = fs.next;
        b.begin();
        b.set_site(s, ns);
        b.emit(Label{StepKind::TimerExpires, site8, sites_[s].recruiter});
      }
    }
    // The lock: `paper` acts on an MSG-DockingReady in flight; `hardened` on
    // the repeated one of the robot docking on its reserved face.
    int docking_slot = -1;
    for (int i = 0; i < k && (st.ready_pending || !paper); ++i) {
      const FreeRobot& f = free_book_[d.free_code[i]];
      if (f.present && f.robot.state == SwarmState::Docking && !f.locked && f.site == s) { docking_slot = i; break; }
    }
    const bool ready_heard = paper ? st.ready_pending : docking_slot >= 0;
    if (ready_heard) {
      const FaceStep fs = face_step(def, st.face, FaceEvent::DockingReadyReceived);
      if (fs.handled && fs.try_lock) {
        const FaceStep closed = face_step(def, st.face, FaceEvent::LockClosed);
        SiteState ns{closed.next, false, false, docking_slot >= 0 ? ChildPhase::AwaitInfo : ChildPhase::Phantom};
        Label label{StepKind::ReceiveDockingReady, site8, sites_[s].recruiter};
        label.phantom = docking_slot < 0;
        if (def.strategy == Strategy::SingleEntry && sites_[s].child != organisms::kNoNode) {
          // The newcomer's ID is a fixed function of its node in this model;
          // a run that would hand it another ID is beyond what it represents.
          const int count_after = organism_count(d) + 1;
          const NodeId id = id_from_info(def, plan_, info_for_child(count_after));
          if ((d.out_of_sync >> sites_[s].recruiter) & 1u || id != node_identity_[sites_[s].child]) {
            throw ModelLimitation("a newcomer would take an ID that differs from the one its node gets in the "
                                  "fault-free order; the abstract model does not represent such runs");
          }
        }
        auto emit_lock = [&](std::uint8_t lost_link, NodeId cut_from) {
          b.begin();
          b.set_site(s, ns);
          if (docking_slot >= 0) {
            FreeRobot locked = free_book_[d.free_code[docking_slot]];
            locked.locked = true;
            b.set_free(docking_slot, locked);
          }
          if (lost_link != 0) {
            const organisms::Tree& t = instance_.target;
            for (NodeId y = 0; y < t.size(); ++y) {
              if (y != sites_[s].recruiter && node_present(d, y) && on_path(t, sites_[s].recruiter, y, cut_from)) {
                b.mark_out_of_sync(y);
              }
            }
          }
          Label l = label;
          l.lost_link = lost_link;
          b.emit(l);
        };
        emit_lock(0, 0);
        if (!sync_fields_.empty()) {
          // MSG-NewRobotAttached lost on the link into node x cuts off x's side.
          for (NodeId x = 0; x < instance_.target.size(); ++x) {
            if (x != sites_[s].recruiter && node_present(d, x)) emit_lock(static_cast<std::uint8_t>(x + 1), x);
          }
        }
        if (faults.dock_fail && paper) {
          // The lock does not close: `paper` has used up its MSG-DockingReady.
          SiteState failed = st;
          failed.ready_pending = false;
          b.begin();
          b.set_site(s, failed);
          Label l = label;
          l.lock_closed = false;
          l.phantom = false;
          b.emit(l);
        }
        // (`hardened` retries on the next copy: a failed lock changes nothing.)
      }
    }
    // The organism info handed over the bus, once the newcomer is in.
    if (st.face.status == FaceStatus::Filled && st.child == ChildPhase::AwaitInfo) {
      bool joined = true;
      for (int i = 0; i < k; ++i) {
        const FreeRobot& f = free_book_[d.free_code[i]];
        if (f.present && f.locked && f.site == s) joined = false;
      }
      const NodeId child = sites_[s].child;
      if (joined && child != organisms::kNoNode) {
        b.begin();
        SiteState ns = st;
        ns.child = ChildPhase::Informed;
        b.set_site(s, ns);
        if (def.strategy == Strategy::MultipleEntries) {
          // Algorithm 4 lines 1-8: with its sequence the robot opens its faces.
          for (int t : faces_of_node_[child]) {
            const FaceStep fs = face_step(def, site(d, t).face, FaceEvent::Open);
            if (fs.handled) b.set_site(t, SiteState{fs.next, false, false, ChildPhase::None});
          }
        }
        b.emit(Label{StepKind::ReceiveInfo, static_cast<std::uint8_t>(s), child});
        if (paper && faults.bus_loss) {
          b.begin();
          SiteState lost = st;
          lost.child = ChildPhase::InfoLost;
          b.set_site(s, lost);
          Label l{StepKind::ReceiveInfo, static_cast<std::uint8_t>(s), child};
          l.delivered = false;
          b.emit(l);
        }
      }
    }
  }

  // ---- organism robots starting recruitment --------------------------------
  if (def.strategy == Strategy::MultipleEntries) {
    // The seed holds the whole sequence from the start (model.md §6, step 0).
    const auto& faces = faces_of_node_[0];
    bool all_closed = !faces.empty();
    for (int t : faces) all_closed = all_closed && site(d, t).face.status == FaceStatus::Closed;
    if (all_closed) {
      b.begin();
      for (int t : faces) b.set_site(t, SiteState{face_step(def, site(d, t).face, FaceEvent::Open).next, false, false, ChildPhase::None});
      b.emit(Label{StepKind::StartRecruitment, static_cast<std::uint8_t>(faces.front()), 0});
    }
  } else {
    const int count = organism_count(d);
    for (NodeId c = 0; c < instance_.target.size(); ++c) {
      const bool informed = c == 0 || (node_site_[c] >= 0 && site(d, node_site_[c]).child == ChildPhase::Informed);
      if (!informed || ((d.out_of_sync >> c) & 1u)) continue;
      bool any = false;
      int first = 0;
      for (Side side : due_faces(def, plan_, node_identity_[c], count)) {
        const int t = find_site(c, side);
        if (t < 0) continue;
        const FaceStep fs = face_step(def, site(d, t).face, FaceEvent::Open);
        if (!fs.handled) continue;
        if (!any) { b.begin(); first = t; }
        any = true;
        b.set_site(t, SiteState{fs.next, false, false, ChildPhase::None});
      }
      if (any) b.emit(Label{StepKind::StartRecruitment, static_cast<std::uint8_t>(first), c});
    }
  }
}

}  // namespace morphcheck::model
