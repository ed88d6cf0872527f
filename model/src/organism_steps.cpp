// Steps of the organism as a whole: locks closing (on whom, pushing whom),
// MSG-NewRobotAttached over the bus, and robots starting to recruit. What
// each robot does is its organism_step; this file only carries the events
// the core's outputs ask for to the robots they reach.

#include <algorithm>
#include <array>
#include <cstring>
#include <optional>
#include <type_traits>
#include <utility>
#include <unordered_map>

#include "morphcheck/model/model_limitation.hpp"
#include "organism_facts.hpp"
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
  check_node_memory(node, after);
}

void AbstractModel::check_node_memory(NodeId node, const OrganismRobot& after) const {
  // The rest of a robot's memory is a fixed function of its node in every
  // run the model represents; a run that leaves it is beyond the model.
  if (!after.informed) return;
  if (instance_.protocol.strategy == Strategy::SingleEntry) {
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
    int attached_count;  // what the copies it passes on carry (hardened single entry)
  };
  std::array<Hop, 32> queue{};
  std::size_t tail = 0;
  queue[tail++] = {origin, origin_step.propagate, origin_step.propagate_except_parent, origin_step.propagate_except_side,
                   origin_step.attached_count};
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
      in.attached_count = hop.attached_count;
      const OrganismStep step = organism_step(c.def, plan_, before, in);
      if (step.next.faces != before.faces) {
        throw std::logic_error("MSG-NewRobotAttached changed a robot's faces; the model's flood carries only counts");
      }
      c.note_robot(y, in, step);
      if (tracks_sync) c.b.set_out_of_sync(y, step.next.count < new_count);
      queue[tail++] = {y, step.propagate, step.propagate_except_parent, step.propagate_except_side, step.attached_count};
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

namespace {

/// The recruiter's two core steps at a lock (the face event heard, then the
/// lock closing), memoised per thread: they are a pure function of the
/// recruiter's local state, which is a function of its node, the faces and
/// child phases of its sites (Decoded::site_core), the count and its sync
/// bit; the search closes the same few locks in many states.
struct LockMemo {
  static constexpr int kBits = 10;
  struct Entry {
    std::uint64_t model = 0;  // 0: empty (serials start at 1)
    std::uint64_t key = 0;
    OrganismStep heard;
    OrganismStep closed;
  };
  std::vector<Entry> entries = std::vector<Entry>(std::size_t{1} << kBits);
};

static_assert(std::is_trivially_copyable_v<OrganismStep>);
static_assert(kFaceEvents <= 8, "the lock memo's key holds a face event in three bits");

}  // namespace

std::uint64_t AbstractModel::robot_state_key(const Decoded& d, NodeId node, int count) const {
  // Node (5 bits), the faces and child phases of its three face sites and
  // its own site (8 bits each), its sync bit, then the count (6 bits): 44 bits.
  std::uint64_t key = node;
  for (int t : node_face_site_[node]) key = (key << 8) | (t < 0 ? 0xffu : d.site_core[static_cast<std::size_t>(t)]);
  const int own = node_site_[node];
  key = (key << 8) | (own < 0 ? 0xffu : d.site_core[static_cast<std::size_t>(own)]);
  key = (key << 1) | ((d.out_of_sync >> node) & 1u);
  return key | (static_cast<std::uint64_t>(count) << 38);
}

std::pair<OrganismStep, OrganismStep> AbstractModel::lock_core_steps(const StepContext& c, int s, FaceEvent ev,
                                                                    FaceInput in) const {
  // The recruiter's local state, then the site (6 bits), the event (3) and its input (2).
  std::uint64_t key = robot_state_key(c.d, sites_[s].recruiter, c.count);
  key |= static_cast<std::uint64_t>(s) << 44 | static_cast<std::uint64_t>(ev) << 50 |
         std::uint64_t{in.in_position} << 53 | std::uint64_t{in.from_grantee} << 54;
  thread_local LockMemo memo;
  LockMemo::Entry& e = memo.entries[(key * 0x9E3779B97F4A7C15ull) >> (64 - LockMemo::kBits)];
  if (e.model != serial_ || e.key != key) {
    e.heard = c.face_event(s, ev, in);
    e.closed = organism_step(c.def, plan_, e.heard.next, c.face_input(s, FaceEvent::LockClosed, {}));
    e.model = serial_;
    e.key = key;
  }
  return {e.heard, e.closed};
}

void AbstractModel::lock_steps(StepContext& c, int s, const SiteState& base, FaceEvent ev, FaceInput in,
                               const Label& label) const {
  const Site& site = sites_[s];
  // Named, not a structured binding: the lambda below captures them, which
  // clang before 16 (the fuzz build's clang 14) does not allow.
  const std::pair<OrganismStep, OrganismStep> core = lock_core_steps(c, s, ev, in);
  const OrganismStep& heard = core.first;
  const OrganismStep& closed = core.second;
  // The latch closes on the body in docking pose at c(s), if there is one:
  // a robot docking there, or (bodies on) one that stalled there.
  const int target = c.pose_slot[s];
  const OrganismRobot& recruiter_before = c.robot(site.recruiter);
  const OrganismRobot& after_heard = heard.next;
  const OrganismInput closed_in = c.face_input(s, FaceEvent::LockClosed, {});
  if (!closed.handled) throw std::logic_error("a lock started on a face that cannot close it");

  // Single entry: the count handed over decides the newcomer's ID. One other
  // than its node's (robots counted out of order, a lock on nobody counted)
  // gives it another node's ID: the child is Misinformed and the run ends
  // there, a violation of shape-correct. A recruiter that missed a
  // MSG-NewRobotAttached lags by an amount the state does not keep, so what
  // it hands over is not known: beyond the model.
  bool misinformed = false;
  if (c.def.strategy == Strategy::SingleEntry && site.child != organisms::kNoNode && target >= 0) {
    if ((c.d.out_of_sync >> site.recruiter) & 1u) {
      throw ModelLimitation("a robot that missed a MSG-NewRobotAttached would hand a newcomer its count; the abstract "
                            "model does not keep by how much it lags");
    }
    misinformed = closed.to_child.info.count != node_handover_count_[site.child];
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
    ns.child = target < 0 ? ChildPhase::Phantom : misinformed ? ChildPhase::Misinformed : ChildPhase::AwaitInfo;
    c.b.set_site(s, ns);
    store_organism_robot(c, site.recruiter, recruiter_before, closed.next);
    Label l = label;
    l.phantom = target < 0;
    l.lost_link = cut == organisms::kNoNode ? 0 : static_cast<std::uint8_t>(cut + 1);
    int pushed = 0;
    if (target >= 0) c.b.set_actor(target);  // the latched robot; its companions in c(s) are pushed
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

/// The per-thread memo of OrganismFacts: direct-mapped, keyed exactly by
/// the model's serial (a model built later may reuse a freed one's address)
/// and the state's organism part (Decoded::site_core and the sync bits).
struct OrganismFactsMemo {
  static constexpr int kBits = 13;
  static constexpr std::size_t kKeyWords = kMaxSites / 8;
  using Key = std::array<std::uint64_t, kKeyWords>;  // Decoded::site_core, eight sites a word
  struct Entry {
    std::uint64_t model = 0;  // 0: empty (serials start at 1)
    std::uint32_t sync = 0;
    Key key{};
    OrganismFacts facts;
  };
  std::vector<Entry> entries = std::vector<Entry>(std::size_t{1} << kBits);
  // The grid rule per set of docked nodes, for the model last asked.
  std::uint64_t geometry_model = 0;
  std::unordered_map<std::uint32_t, std::uint64_t> open_by_occupancy;
};

thread_local OrganismFactsMemo organism_memo;

/// The core's answer to Decide per robot local state (robot_state_key).
struct DecideMemo {
  static constexpr int kBits = 12;
  struct Entry {
    std::uint64_t model = 0;  // 0: empty (serials start at 1)
    std::uint64_t key = 0;
    bool handled = false;
    std::array<Face, organisms::kSideCount> faces{};
    Side first = Side::Back;
  };
  std::vector<Entry> entries = std::vector<Entry>(std::size_t{1} << kBits);
};

}  // namespace

OrganismFacts AbstractModel::compute_organism_facts(const Decoded& d) const {
  OrganismFacts f;
  const int count = organism_count(d);
  f.count = static_cast<std::uint8_t>(count);
  f.off_target = off_target(d);
  f.complete = complete(d);
  OrganismFactsMemo& memo = organism_memo;
  if (memo.geometry_model != serial_) {
    memo.open_by_occupancy.clear();
    memo.geometry_model = serial_;
  }
  const std::uint32_t occupied = present_nodes(d);
  auto [it, fresh] = memo.open_by_occupancy.try_emplace(occupied, 0);
  if (fresh) it->second = geometric_open_sites(occupied);
  f.open = it->second;
  f.starts_known = true;
  // Every organism robot, informed and in organism mode, asks the core
  // whether recruitment is required now (table 2, #9). The answer is a
  // pure function of the robot's local state, memoised per thread too:
  // organism parts differ mostly in robots other than the one asked.
  thread_local DecideMemo decided;
  for (NodeId robot = 0; robot < instance_.target.size(); ++robot) {
    if (!node_present(d, robot)) continue;
    const std::uint64_t key = robot_state_key(d, robot, count);
    DecideMemo::Entry& e = decided.entries[(key * 0x9E3779B97F4A7C15ull) >> (64 - DecideMemo::kBits)];
    if (e.model != serial_ || e.key != key) {
      const OrganismRobot before = organism_robot(d, robot, count);
      OrganismInput in;
      in.event = OrganismEvent::Decide;
      const OrganismStep step = before.informed ? organism_step(instance_.protocol, plan_, before, in) : OrganismStep{};
      if (step.handled) check_node_memory(robot, step.next);
      e.model = serial_;
      e.key = key;
      e.handled = step.handled;
      e.faces = step.next.faces;
      if (step.handled) e.first = *step.opened.begin();
    }
    if (!e.handled) continue;
    if (f.starts == OrganismFacts::kMaxStarts) {
      f.starts_known = false;
      return f;
    }
    RecruitmentStart& start = f.start[f.starts++];
    start.robot = robot;
    start.label_site = static_cast<std::uint8_t>(face_site(robot, e.first));
    for (Side side : organisms::kAllSides) {
      const int t = node_face_site_[robot][static_cast<int>(side)];
      const Face before = t < 0 ? Face{} : site(d, t).face;
      if (e.faces[static_cast<int>(side)] == before) continue;
      if (t < 0) throw std::logic_error("the protocol core opened a face the model has no site for");
      // Only the face changes: the messages in flight stay with the state
      // (StepContext applies the change to each state's own record).
      start.site[start.changes] = static_cast<std::uint8_t>(t);
      start.face[start.changes] = e.faces[static_cast<int>(side)];
      ++start.changes;
    }
  }
  return f;
}

const OrganismFacts& AbstractModel::organism_facts(const Decoded& d) const {
  OrganismFactsMemo& memo = organism_memo;
  const std::size_t n = sites_.size();
  const std::size_t words = (n + 7) / 8;
  OrganismFactsMemo::Key key;
  std::uint64_t h = serial_ * 0x9E3779B97F4A7C15ull ^ d.out_of_sync;
  for (std::size_t w = 0; w < words; ++w) {
    std::memcpy(&key[w], d.site_core.data() + 8 * w, 8);
    if (8 * (w + 1) > n) key[w] &= ~std::uint64_t{0} >> (64 - 8 * (n - 8 * w));  // only this model's sites
    h = (h ^ key[w]) * 0xBF58476D1CE4E5B9ull;
  }
  OrganismFactsMemo::Entry& e = memo.entries[(h ^ (h >> 31)) >> (64 - OrganismFactsMemo::kBits)];
  bool hit = e.model == serial_ && e.sync == d.out_of_sync;
  for (std::size_t w = 0; hit && w < words; ++w) hit = e.key[w] == key[w];
  if (!hit) {
    e.facts = compute_organism_facts(d);
    e.model = serial_;
    e.sync = d.out_of_sync;
    std::copy(key.begin(), key.begin() + static_cast<std::ptrdiff_t>(words), e.key.begin());
  }
  return e.facts;
}

std::uint64_t AbstractModel::open_sites(const Decoded& d) const { return organism_facts(d).open; }

void AbstractModel::recruitment_starts(StepContext& c) const {
  if (c.facts.starts_known && !c.b.recording()) {
    for (int i = 0; i < c.facts.starts; ++i) {
      const RecruitmentStart& start = c.facts.start[i];
      if (!c.in_organism(start.robot)) continue;  // latched, but its controller has not noticed
      c.b.begin();
      for (int k = 0; k < start.changes; ++k) {
        SiteState ns = site(c.d, start.site[k]);
        ns.face = start.face[k];
        c.b.set_site(start.site[k], ns);
      }
      c.b.emit(Label{StepKind::StartRecruitment, start.label_site, start.robot});
    }
    return;
  }
  // Traces (which record every core input) and the rare organism part with
  // more starts than the memo holds ask the core robot by robot.
  for (NodeId robot = 0; robot < instance_.target.size(); ++robot) {
    if (!c.in_organism(robot)) continue;
    const OrganismRobot& before = c.robot(robot);
    if (!before.informed) continue;
    OrganismInput in;
    in.event = OrganismEvent::Decide;
    const OrganismStep step = organism_step(c.def, plan_, before, in);
    if (!step.handled) continue;
    c.b.begin();
    c.note_robot(robot, in, step);
    store_organism_robot(c, robot, before, step.next);
    c.b.emit(Label{StepKind::StartRecruitment, static_cast<std::uint8_t>(face_site(robot, *step.opened.begin())), robot});
  }
}

}  // namespace morphcheck::model
