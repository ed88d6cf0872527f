// The abstraction of a running experiment into the abstract model's terms:
// organism robots are mapped to target nodes by the welds from the seed,
// each candidate site shows its recruiter's face (the facade's) and its
// child's phase, and every robot in swarm mode shows its core state, whether
// a filled face holds it, whether it is dead and, aligning or docking, the
// site it stands at.

#include "conformance_abstraction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "morphcheck/model/describe.hpp"

namespace morphcheck::sim::conformance {

namespace {

using model::ChildPhase;
using model::FaceStatus;
using model::SwarmState;
using organisms::Side;

// The protocol's sides are the sim faces of the same name (back, left, right).
constexpr std::array<Face, organisms::kSideCount> kFaceOfSide{Face::back, Face::left, Face::right};
constexpr Face face_of(Side s) { return kFaceOfSide[static_cast<std::size_t>(s)]; }

bool site_observed(SwarmState s) { return s == SwarmState::Alignment || s == SwarmState::Docking; }

}  // namespace

FreeKey free_key(SwarmState state, bool granted, bool releasing, bool locked, bool dead, int site) {
  return static_cast<FreeKey>(static_cast<unsigned>(state) | (unsigned{granted} << 3) | (unsigned{releasing} << 4) |
                              (unsigned{locked} << 5) | (unsigned{dead} << 6) |
                              (static_cast<unsigned>(site + 1) << 7));
}

FreeKey free_key(const model::FreeRobot& f) {
  const SwarmState st = f.robot.state;
  // A robot dead far away is, to the model, one that never moves again.
  const bool dead = f.dead && st != SwarmState::Flocking && st != SwarmState::LocateBeacon;
  // A dead robot's releasing flag is void (the model clears it at death).
  return free_key(st, f.robot.granted, f.robot.releasing && !dead, f.locked, dead,
                  site_observed(st) || f.locked ? f.site : -1);
}

std::uint8_t site_key(const model::SiteState& s) {
  const ChildPhase child = s.child == ChildPhase::InfoLost ? ChildPhase::AwaitInfo : s.child;
  return static_cast<std::uint8_t>(static_cast<unsigned>(s.face.status) | (unsigned{s.face.beacon} << 3) |
                                   (static_cast<unsigned>(child) << 4));
}

std::vector<KeyCount> key_counts(const Observation& o) {
  std::vector<FreeKey> keys;
  keys.reserve(o.free.size());
  for (const FreeView& v : o.free) keys.push_back(v.key);
  std::sort(keys.begin(), keys.end());
  std::vector<KeyCount> out;
  for (FreeKey k : keys) {
    if (out.empty() || out.back().key != k) out.push_back({k, 0});
    ++out.back().count;
  }
  return out;
}

Observation initial_observation(const model::AbstractModel& m, const Experiment& x) {
  Observation o;
  o.sites.assign(m.sites().size(), site_key(model::SiteState{}));
  const FreeKey flocking = free_key(SwarmState::Flocking, false, false, false, false, -1);
  for (BodyId b = 0; b < static_cast<BodyId>(x.config().robots); ++b) {
    if (!x.controller(b).robot().in_organism()) o.free.push_back({b, flocking});
  }
  return o;
}

Abstraction::Abstraction(const Experiment& x, const model::AbstractModel& m, BodyId seed)
    : x_(x), m_(m), seed_(seed), node_body_(m.instance().target.size(), kNoBody),
      locked_site_(static_cast<std::size_t>(x.config().robots), -1),
      site_of_(static_cast<std::size_t>(x.config().robots), -1),
      state_of_(static_cast<std::size_t>(x.config().robots), SwarmState::Flocking) {}

// Robots are nodes by the welds from the seed: the robot locked on node n's
// face f is n's child on that side. A weld whose recruiter has not yet
// handled its lock closing (one control period) is not a lock yet.
void Abstraction::map_organism() {
  std::fill(node_body_.begin(), node_body_.end(), kNoBody);
  std::fill(locked_site_.begin(), locked_site_.end(), -1);
  node_body_[organisms::Tree::root()] = seed_;
  const World& w = x_.world();
  const organisms::Tree& t = m_.instance().target;
  std::vector<organisms::NodeId> queue{organisms::Tree::root()};
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const organisms::NodeId n = queue[i];
    const model::Robot& r = x_.controller(node_body_[n]).robot();
    if (!r.in_organism()) continue;
    for (Side side : organisms::kAllSides) {
      if (r.organism().face(side).status != FaceStatus::Filled) continue;
      const FaceLink& l = w.link(node_body_[n], face_of(side));
      if (l.latch != LatchState::closed || l.partner >= locked_site_.size()) continue;
      if (x_.controller(l.partner).robot().in_organism()) {
        const organisms::NodeId child = t.child(n, side);
        if (child == organisms::kNoNode) continue;  // off the target: the site's record says so
        node_body_[child] = l.partner;
        queue.push_back(child);
      } else if (const int s = m_.find_site(n, side); s >= 0) {
        locked_site_[l.partner] = s;
      }
    }
  }
}

// The site a robot aligning or docking is at, measured from its pose on the
// model's grid. Docking: the face nearest its front (it presses against it).
// Aligning: the lit site on whose approach line it stands, as far as its
// beacon reaches. The robot must be in front of the face, within the
// beacon's cone (SimDef::beacon_emission_deg) and its range from the face;
// of those, the one whose line from the face through c(s) and a(s) is
// nearest it (a robot 25 cm from the organism, between two lit faces, may be
// nearer the other face's centre and still be on this face's line).
int Abstraction::measure_site(BodyId robot, bool aligning) const {
  const World& w = x_.world();
  const SimDef& def = w.def();
  const double half = def.robot_side_m / 2;
  const double cos_cone = std::cos(def.beacon_emission_deg * 0.5 * 3.14159265358979323846 / 180.0);
  const Pose p = w.pose(robot);
  const double fx = p.x + half * std::cos(p.heading), fy = p.y + half * std::sin(p.heading);
  int nearest = -1, on_line = -1;
  double nearest_d = std::numeric_limits<double>::infinity(), line_d = nearest_d;
  for (std::size_t s = 0; s < m_.sites().size(); ++s) {
    const model::Site& site = m_.sites()[s];
    const BodyId r = node_body_[site.recruiter];
    if (r == kNoBody || !x_.controller(r).robot().in_organism()) continue;
    const bool lit = x_.controller(r).robot().organism().face(site.side).beacon;
    const Pose q = w.pose(r);
    const double a = q.heading + face_angle(face_of(site.side));
    const double nx = std::cos(a), ny = std::sin(a);                  // the face's outward normal
    const double cx = q.x + half * nx, cy = q.y + half * ny;          // the face's centre
    const double d = std::hypot(cx - fx, cy - fy);
    if (d < nearest_d && (!aligning || lit)) {
      nearest_d = d;
      nearest = static_cast<int>(s);
    }
    if (!aligning || !lit) continue;
    const double vx = p.x - cx, vy = p.y - cy;
    const double along = vx * nx + vy * ny, across = std::abs(vx * ny - vy * nx);
    const double dist = std::hypot(vx, vy);
    if (along <= 0 || along < cos_cone * dist || dist > def.beacon.range_m + def.robot_side_m) continue;
    if (across < line_d) {
      line_d = across;
      on_line = static_cast<int>(s);
    }
  }
  return on_line >= 0 ? on_line : nearest;
}

FreeView Abstraction::view_of(BodyId b, Observation& o) {
  const model::Newcomer& n = x_.controller(b).robot().swarm();
  const bool dead = x_.world().dead(b) && n.state != SwarmState::Flocking && n.state != SwarmState::LocateBeacon;
  if (site_observed(n.state) && (n.state != state_of_[b] || site_of_[b] < 0)) {
    site_of_[b] = measure_site(b, n.state == SwarmState::Alignment);
    if (site_of_[b] < 0) site_of_[b] = measure_site(b, false);
  }
  if (!site_observed(n.state)) site_of_[b] = -1;
  state_of_[b] = n.state;
  const int locked = locked_site_[b];
  if (locked >= 0 && n.state != SwarmState::Docking && n.state != SwarmState::Recover && o.problem.empty()) {
    o.problem = fmt::format("body {}, in {}, is locked on {}", b, model::to_string(n.state), model::site_name(m_, locked));
  }
  const ProtocolCounters& c = x_.controller(b).counters();
  return {b, free_key(n.state, n.granted, n.releasing && !dead, locked >= 0, dead, locked >= 0 ? locked : site_of_[b]),
          c.expellings, c.recoveries, c.give_ups};
}

Observation Abstraction::observe() {
  map_organism();
  Observation o;
  o.sites.resize(m_.sites().size());
  for (std::size_t s = 0; s < m_.sites().size(); ++s) {
    const model::Site& site = m_.sites()[s];
    model::SiteState st;
    const BodyId r = node_body_[site.recruiter];
    if (r != kNoBody && x_.controller(r).robot().in_organism()) {
      st.face = x_.controller(r).robot().organism().face(site.side);
      if (st.face.status == FaceStatus::Filled) {
        const FaceLink& l = x_.world().link(r, face_of(site.side));
        if (l.latch != LatchState::closed) {
          st.child = ChildPhase::Phantom;
        } else if (!x_.controller(l.partner).robot().in_organism()) {
          st.child = ChildPhase::AwaitInfo;
        } else {
          st.child = x_.controller(l.partner).robot().organism().informed ? ChildPhase::Informed : ChildPhase::AwaitInfo;
        }
      }
    }
    o.sites[s] = site_key(st);
  }
  // A lock on a face the model has no site for (off the candidate sites).
  for (organisms::NodeId n = 0; n < node_body_.size() && o.problem.empty(); ++n) {
    if (node_body_[n] == kNoBody) continue;
    const model::Robot& r = x_.controller(node_body_[n]).robot();
    for (Side side : organisms::kAllSides) {
      if (r.in_organism() && r.organism().face(side).status != FaceStatus::Closed && m_.find_site(n, side) < 0) {
        o.problem = fmt::format("body {} opened its {} face, which the model has no site for", node_body_[n],
                                organisms::side_name(side));
      }
    }
  }
  for (BodyId b = 0; b < static_cast<BodyId>(x_.config().robots); ++b) {
    if (x_.controller(b).robot().in_organism()) continue;
    o.free.push_back(view_of(b, o));
  }
  return o;
}

bool matches(const model::AbstractModel& m, const model::Decoded& d, const Observation& o,
             const std::vector<KeyCount>& counts) {
  for (std::size_t s = 0; s < o.sites.size(); ++s) {
    if (site_key(m.site(d, static_cast<int>(s))) != o.sites[s]) return false;
  }
  // The capped model: a code held by `cap` slots stands for that many or more.
  struct Held {
    FreeKey key;
    int count;
    bool saturated;
  };
  std::array<Held, model::kMaxFreeSlots> held{};
  int n = 0;
  const int slots = m.free_slots();
  for (int i = 0; i < slots;) {
    const std::uint16_t code = d.free_code[static_cast<std::size_t>(i)];
    if (code == 0) break;
    int j = i;
    while (j < slots && d.free_code[static_cast<std::size_t>(j)] == code) ++j;
    const FreeKey k = free_key(m.free_robot(code));
    const bool saturated = m.free_cap() > 0 && j - i >= m.free_cap();
    int at = 0;
    while (at < n && held[static_cast<std::size_t>(at)].key != k) ++at;
    if (at == n) held[static_cast<std::size_t>(n++)] = {k, 0, false};
    held[static_cast<std::size_t>(at)].count += j - i;
    held[static_cast<std::size_t>(at)].saturated |= saturated;
    i = j;
  }
  if (static_cast<std::size_t>(n) != counts.size()) return false;
  for (const KeyCount& c : counts) {
    int at = 0;
    while (at < n && held[static_cast<std::size_t>(at)].key != c.key) ++at;
    if (at == n) return false;
    const Held& h = held[static_cast<std::size_t>(at)];
    if (h.saturated ? c.count < h.count : c.count != h.count) return false;
  }
  return true;
}

}  // namespace morphcheck::sim::conformance
