// Steps of the organism as a whole: locks closing (on whom, pushing whom),
// MSG-NewRobotAttached over the bus, and robots starting to recruit. What
// each robot does is its organism_step; this file only carries the events
// the core's outputs ask for to the robots they reach.

#include <array>
#include <optional>

#include "morphcheck/model/model_limitation.hpp"
#include "step_context.hpp"

namespace morphcheck::model {

void AbstractModel::store_organism_robot(StepContext& c, NodeId node, const OrganismRobot& before,
                                         const OrganismRobot& after) const {
  for (Side side : organisms::kAllSides) {
    if (after.face(side) == before.face(side)) continue;
    const int t = node_face_site_[node][static_cast<int>(side)];
    if (t < 0) throw std::logic_error("the protocol core opened a face the model has no site for");
    SiteState ns = c.b.site(t);
    ns.face = after.face(side);
    c.b.set_site(t, ns);
  }
  // The rest of a robot's memory is a fixed function of its node in every
  // run the model represents; a run that leaves it is beyond the model.
  if (!after.informed) return;
  if (c.def.strategy == Strategy::SingleEntry) {
    if (after.id != node_identity_[node]) {
      throw ModelLimitation("a robot would take an ID that differs from the one its node gets in the fault-free "
                            "order; the abstract model does not represent such runs");
    }
  } else if (after.sequence != node_sequence_[node]) {
    throw ModelLimitation("a robot would hold a sequence other than its node's; the abstract model does not represent such runs");
  }
}

void AbstractModel::flood_new_robot(StepContext& c, NodeId origin, const OrganismStep& origin_step, NodeId cut) const {
  const organisms::Tree& t = instance_.target;
  const bool tracks_sync = !sync_fields_.empty();
  // MSG-NewRobotAttached changes only counts (checked below whenever the
  // flood runs), and without a way to fall out of sync the state keeps no
  // count of its own: every robot's is the organism's. The flood then could
  // change nothing in the successor, so the search skips it; traces (and
  // so the facade replay test) still run it robot by robot.
  if (!tracks_sync && !c.b.recording()) return;
  const int new_count = c.count + 1;
  std::uint32_t reached = 1u << origin;
  // A robot the copy reached, and whom the core asks it to pass it on to.
  struct Hop {
    NodeId node;
    bool propagate;
    bool except_parent;
    std::optional<Side> except_side;
  };
  std::array<Hop, 32> queue{};
  std::size_t tail = 0;
  queue[tail++] = {origin, origin_step.propagate, origin_step.propagate_except_parent, origin_step.propagate_except_side};
  for (std::size_t i = 0; i < tail; ++i) {
    const Hop hop = queue[i];
    if (!hop.propagate) continue;
    auto pass_to = [&](NodeId y, bool from_parent, Side side_at_y) {
      if (y == organisms::kNoNode || (reached >> y) & 1u || y == cut || !node_present(c.d, y)) return;
      reached |= 1u << y;
      // A robot still waiting for its organism info finds this copy behind
      // it on the bus (FIFO), and has no children to pass it to.
      if (!c.in_organism(y)) return;
      const OrganismRobot& before = c.robot(y);
      if (!before.informed) return;
      OrganismInput in;
      in.event = OrganismEvent::NewRobotAttached;
      in.from_parent = from_parent;
      in.side = side_at_y;
      const OrganismStep step = organism_step(c.def, plan_, before, in);
      if (step.next.faces != before.faces) {
        throw std::logic_error("MSG-NewRobotAttached changed a robot's faces; the model's flood carries only counts");
      }
      c.note_robot(y, in, step);
      if (tracks_sync) c.b.set_out_of_sync(y, step.next.count < new_count);
      queue[tail++] = {y, step.propagate, step.propagate_except_parent, step.propagate_except_side};
    };
    const organisms::Node& node = t.node(hop.node);
    // Up to the parent, unless that is where it came from.
    if (hop.node != organisms::Tree::root() && !hop.except_parent) pass_to(node.parent, false, node.side_in_parent);
    for (Side side : organisms::kAllSides) {
      if (hop.except_side && *hop.except_side == side) continue;
      const NodeId child = node.child[static_cast<int>(side)];
      if (child == organisms::kNoNode || node_site_[child] != face_site(hop.node, side)) continue;
      pass_to(child, true, side);
    }
  }
  // Robots the copy did not reach lag behind from now on.
  if (tracks_sync) {
    for (NodeId y = 0; y < t.size(); ++y) {
      if (!((reached >> y) & 1u) && node_present(c.d, y)) c.b.set_out_of_sync(y, true);
    }
  }
}

void AbstractModel::lock_steps(StepContext& c, int s, const SiteState& base, FaceEvent ev, FaceInput in,
                               const Label& label) const {
  const Site& site = sites_[s];
  const OrganismStep heard = c.face_event(s, ev, in);
  // The latch closes on the body in docking pose at c(s), if there is one:
  // a robot docking there, or (bodies on) one that stalled there.
  const int target = c.pose_slot[s];
  const OrganismRobot& recruiter_before = c.robot(site.recruiter);
  OrganismRobot after_heard = heard.next;
  const OrganismInput closed_in = c.face_input(s, FaceEvent::LockClosed, {});
  const OrganismStep closed = organism_step(c.def, plan_, after_heard, closed_in);
  if (!closed.handled) throw std::logic_error("a lock started on a face that cannot close it");

  if (c.def.strategy == Strategy::SingleEntry && site.child != organisms::kNoNode) {
    if (closed.to_child.info.count != node_handover_count_[site.child] || ((c.d.out_of_sync >> site.recruiter) & 1u)) {
      throw ModelLimitation("a newcomer would be handed a count that differs from the one its node gets in the "
                            "fault-free order; the abstract model does not represent such runs");
    }
  } else if (c.def.strategy == Strategy::MultipleEntries && site.child != organisms::kNoNode &&
             closed.to_child.sequence != node_sequence_[site.child]) {
    throw std::logic_error("the core handed over a sequence the model did not precompute");
  }

  auto emit_closed = [&](NodeId cut) {
    c.b.begin();
    c.note_face(s, ev, in, heard);
    c.note_robot(site.recruiter, closed_in, closed);
    SiteState ns = base;
    ns.face = closed.next.face(site.side);
    ns.in_range_pending = false;  // messages in flight to the face are dropped at the lock
    ns.ready_pending = false;
    ns.child = target >= 0 ? ChildPhase::AwaitInfo : ChildPhase::Phantom;
    c.b.set_site(s, ns);
    store_organism_robot(c, site.recruiter, recruiter_before, closed.next);
    Label l = label;
    l.phantom = target < 0;
    l.lost_link = cut == organisms::kNoNode ? 0 : static_cast<std::uint8_t>(cut + 1);
    int pushed = 0;
    for (int i = 0; i < c.slots; ++i) {
      const FreeRobot& f = free_book_[c.d.free_code[i]];
      if (!f.present) continue;
      if (i == target) {
        FreeRobot locked = f;
        locked.locked = true;
        c.b.set_free(i, locked);
      } else if (world_.in_docking_cell(f.site, f.spot, s)) {
        // A body in the cell the organism now fills is pushed out: a live
        // robot stalls (a collision, not an overlap), a dead one is shoved aside.
        ++pushed;
        if (f.dead) {
          c.b.set_free_code(i, dead_away_code_);
        } else {
          const NewcomerStep stalled = newcomer_step(c.def, f.robot, NewcomerEvent::Stalled);
          FreeRobot out = f;
          if (stalled.handled) out.robot = stalled.next;
          out.spot = Spot::Away;
          if (c.b.recording()) c.b.note_free(c.d.free_code[i], RobotEvent::of(NewcomerEvent::Stalled), describe(out.robot));
          c.b.set_free(i, out);
        }
      }
    }
    l.pushed = static_cast<std::uint8_t>(std::min(pushed, 15));
    flood_new_robot(c, site.recruiter, closed, cut);
    c.b.emit(l);
  };
  emit_closed(organisms::kNoNode);
  if (c.faults.bus_loss && !sync_fields_.empty()) {
    // MSG-NewRobotAttached lost on the link into node x cuts off x's side.
    for (NodeId x = 0; x < instance_.target.size(); ++x) {
      if (x != site.recruiter && node_present(c.d, x)) emit_closed(x);
    }
  }
  if (c.faults.dock_fail) {
    // The lock does not close: `paper` has used up its MSG-DockingReady,
    // `hardened` tries again on the next copy (the state may not change).
    const OrganismInput failed_in = c.face_input(s, FaceEvent::LockFailed, {});
    const OrganismStep failed = organism_step(c.def, plan_, after_heard, failed_in);
    c.b.begin();
    c.note_face(s, ev, in, heard);
    c.note_robot(site.recruiter, failed_in, failed);
    SiteState ns = base;
    ns.face = failed.next.face(site.side);
    c.b.set_site(s, ns);
    Label l = label;
    l.lock_closed = false;
    c.b.emit(l);
  }
}

namespace {

/// The core's answer to Decide, memoised per thread: the step is a pure
/// function of the robot's local state, and almost every state asks the same
/// few questions of every robot. The key is the part of the local state that
/// varies for one node (its faces, whether it is informed, its count); the
/// rest (ID, sequence) is a fixed function of the node.
struct DecideMemo {
  static constexpr std::size_t kWays = 4096;
  struct Entry {
    std::uint64_t key = ~std::uint64_t{0};
    bool handled = false;
    std::array<Face, organisms::kSideCount> faces{};
    Side first = Side::Back;
  };
  std::uint64_t model = 0;  // AbstractModel::serial(): addresses are reused
  std::array<Entry, kWays> entries{};
};

/// The robot's local state for Decide is a function of its node, its sites'
/// codes, the organism's count and its sync bit, so those are the key.
std::uint64_t decide_key(NodeId node, const std::array<int, organisms::kSideCount>& sites, const Decoded& d, int count) {
  std::uint64_t key = node;
  for (int t : sites) key = (key << 8) | (t < 0 ? 0xffu : d.site_code[static_cast<std::size_t>(t)]);
  key = (key << 7) | static_cast<std::uint64_t>(count & 0x7f);
  return (key << 1) | ((d.out_of_sync >> node) & 1u);
}

}  // namespace

void AbstractModel::recruitment_starts(StepContext& c) const {
  // Every organism robot, informed and in organism mode, asks the core
  // whether recruitment is required now (table 2, #9).
  thread_local DecideMemo memo;
  if (memo.model != serial_) {
    memo = DecideMemo{};
    memo.model = serial_;
  }
  for (NodeId robot = 0; robot < instance_.target.size(); ++robot) {
    if (!c.in_organism(robot)) continue;
    // Informedness is part of the site code of the robot's own site.
    const int own = node_site_[robot];
    const std::uint64_t key = decide_key(robot, node_face_site_[robot], c.d, c.count) ^
                              (own < 0 ? 0 : static_cast<std::uint64_t>(c.d.site_code[static_cast<std::size_t>(own)]) << 56);
    DecideMemo::Entry& e = memo.entries[(key * 0x9E3779B97F4A7C15ull) >> 52];
    if (e.key == key && !e.handled && !c.b.recording()) continue;  // asked before: nothing to do
    const OrganismRobot& before = c.robot(robot);
    if (!before.informed) continue;
    OrganismInput in;
    in.event = OrganismEvent::Decide;
    if (e.key != key || c.b.recording()) {
      const OrganismStep step = organism_step(c.def, plan_, before, in);
      e.key = key;
      e.handled = step.handled;
      e.faces = step.next.faces;
      if (step.handled) e.first = *step.opened.begin();
      if (step.handled && c.b.recording()) {
        c.b.begin();
        c.note_robot(robot, in, step);
        store_organism_robot(c, robot, before, step.next);
        c.b.emit(Label{StepKind::StartRecruitment, static_cast<std::uint8_t>(face_site(robot, e.first)), robot});
        continue;
      }
    }
    if (!e.handled) continue;
    OrganismRobot after = before;
    after.faces = e.faces;
    c.b.begin();
    store_organism_robot(c, robot, before, after);
    c.b.emit(Label{StepKind::StartRecruitment, static_cast<std::uint8_t>(face_site(robot, e.first)), robot});
  }
}

}  // namespace morphcheck::model
