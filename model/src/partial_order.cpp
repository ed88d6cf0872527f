// The model's side of the partial-order reduction: clusters of sites, the
// steps each cluster owns, and the conditions under which a cluster's
// enabled steps may stand for all of a state's steps. The argument is in
// docs/checker.md, "Partial-order reduction"; each check below names the
// condition it serves.

#include "morphcheck/model/partial_order.hpp"

#include <algorithm>
#include <bit>
#include <numeric>
#include <unordered_map>

namespace morphcheck::model {

namespace {

/// Union-find over the sites.
struct Unions {
  std::vector<int> parent;
  explicit Unions(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[static_cast<std::size_t>(x)] != x) x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    return x;
  }
  void join(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

bool is_free_kind(StepKind k) {
  switch (k) {
    case StepKind::HearRecruitment: case StepKind::LeaveLocate: case StepKind::SeeBeacon: case StepKind::LoseBeacon:
    case StepKind::HearExpelling: case StepKind::Align: case StepKind::SenseLock: case StepKind::Stall:
    case StepKind::Recover: case StepKind::Die: case StepKind::Grant: case StepKind::ReceiveRelease:
    case StepKind::GiveUp:  // reads its own site's record (the copy in flight), as a face step of its cluster writes it
      return true;
    default:
      return false;
  }
}

/// A free robot whose record ties it to its site (and whose steps the
/// site's cluster owns), as opposed to one in the flocking pool.
bool at_site(const FreeRobot& f) {
  return f.present && !f.dead && !f.locked && f.robot.state != SwarmState::Flocking && has_site(f);
}

/// A robot tied to no site (Flocking, or recovering away from any cell):
/// no step but its own reads its record (it heads for no face, has no
/// body in a cell, is in no site's counts).
bool in_pool(const FreeRobot& f) { return f.present && !f.dead && !f.locked && !has_site(f); }

}  // namespace

PartialOrder::PartialOrder(const AbstractModel& model) : m_(model) {
  const Instance& inst = m_.instance();
  if (inst.free_cap > 0) {
    unsupported_ = "the capped model of any K (a step may stand for several robots)";
  } else if (inst.faults.death) {
    unsupported_ = "the death fault (whether anyone has died is read by every robot's steps)";
  } else if (inst.protocol.strategy == Strategy::SingleEntry && inst.protocol.variant == Variant::Paper && inst.faults.bus_loss) {
    unsupported_ = "single entry with bus-loss (MSG-NewRobotAttached writes every robot's sync bit)";
  }
  const auto& sites = m_.sites();
  const int n = static_cast<int>(sites.size());
  Unions u(std::max(n, 1));
  for (int s = 0; s < n; ++s) {
    for (int t = s + 1; t < n; ++t) {
      const Site& a = sites[static_cast<std::size_t>(s)];
      const Site& b = sites[static_cast<std::size_t>(t)];
      // Crosstalk: a message for one face of a recruiter is heard on its
      // neighbouring faces. Without it, a recruiter's faces are written one
      // at a time (a face event changes only its own face, Decide only the
      // faces that accept Open: condition (c)).
      bool join = inst.faults.crosstalk && a.recruiter == b.recruiter;
      // Shared cells: bodies there occlude, block and are pushed across sites.
      if (m_.world().has_bodies()) {
        for (organisms::Cell x : {a.geometry.cell, a.geometry.approach}) {
          join = join || x == b.geometry.cell || x == b.geometry.approach;
        }
      }
      if (join) u.join(s, t);
    }
  }
  cluster_of_site_.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> index_of_root(static_cast<std::size_t>(std::max(n, 1)), -1);
  for (int s = 0; s < n; ++s) {
    const int r = u.find(s);
    if (index_of_root[static_cast<std::size_t>(r)] < 0) {
      index_of_root[static_cast<std::size_t>(r)] = static_cast<int>(cluster_sites_.size());
      cluster_sites_.push_back(0);
    }
    const int k = index_of_root[static_cast<std::size_t>(r)];
    cluster_of_site_[static_cast<std::size_t>(s)] = k;
    cluster_sites_[static_cast<std::size_t>(k)] |= std::uint64_t{1} << s;
  }
  docks_elsewhere_.assign(cluster_sites_.size(), 0);
  for (std::size_t k = 0; k < cluster_sites_.size(); ++k) {
    for (int t = 0; t < n; ++t) {
      const NodeId child = sites[static_cast<std::size_t>(t)].child;
      if (cluster_of_site_[static_cast<std::size_t>(t)] != static_cast<int>(k) && child != organisms::kNoNode) {
        docks_elsewhere_[k] |= 1u << child;
      }
    }
  }
}

int PartialOrder::cluster_of_step(const Label& label) const {
  if (is_free_kind(label.kind)) {
    // New arrivals (HearRecruitment), joining the organism (SenseLock) and
    // death read or write what every cluster shares.
    if (label.kind == StepKind::HearRecruitment || label.kind == StepKind::SenseLock || label.kind == StepKind::Die) return -1;
    const FreeRobot& f = m_.free_robot(label.actor);
    if (!at_site(f)) return -1;
    return cluster_of_site_[f.site];
  }
  switch (label.kind) {
    case StepKind::ReceiveInRange: case StepKind::TimerExpires: case StepKind::ReceiveDockingReady:
    case StepKind::GrantTimeout:
      // A lock among these is caught by writes_inside (its face becomes Filled).
      return cluster_of_site_[label.site];
    default:
      // StartRecruitment, ReceiveInfo (they change what every robot reads:
      // faces opening, a robot informed) and anything else.
      return -1;
  }
}

bool PartialOrder::writes_inside(const Decoded& d, const std::uint64_t* next, int cluster) const {
  Decoded n;
  m_.decode(next, n);
  if (n.out_of_sync != d.out_of_sync) return false;
  const int sites = static_cast<int>(m_.sites().size());
  for (int t = 0; t < sites; ++t) {
    if (n.site_code[static_cast<std::size_t>(t)] == d.site_code[static_cast<std::size_t>(t)]) continue;
    if (cluster_of_site_[static_cast<std::size_t>(t)] != cluster) return false;
    const SiteState& a = m_.site(d, t);
    const SiteState& b = m_.site(n, t);
    // A filled site's record is read by the child robot (its own site) and
    // the properties; a lock (a face becoming Filled) changes the organism.
    if (a.face.status == FaceStatus::Filled || b.face.status == FaceStatus::Filled) return false;
    // Beacons are what beacon-discipline reads, against the open sites and
    // (single entry) the count, which other clusters' locks change.
    if (a.face.beacon != b.face.beacon || a.child != b.child) return false;
  }
  // The free robots: a multiset diff of the sorted codes (largest first).
  const int slots = m_.free_slots();
  int i = 0;
  int j = 0;
  auto removed_ok = [&](std::uint16_t code) {
    const FreeRobot& f = m_.free_robot(code);
    return at_site(f) && cluster_of_site_[f.site] == cluster;
  };
  auto added_ok = [&](std::uint16_t code) {
    const FreeRobot& f = m_.free_robot(code);
    return in_pool(f) || (at_site(f) && cluster_of_site_[f.site] == cluster);
  };
  while (i < slots || j < slots) {
    const std::uint16_t a = i < slots ? d.free_code[static_cast<std::size_t>(i)] : 0;
    const std::uint16_t b = j < slots ? n.free_code[static_cast<std::size_t>(j)] : 0;
    if (a == b) {
      if (a == 0) break;
      ++i;
      ++j;
    } else if (a > b) {
      if (!removed_ok(a)) return false;
      ++i;
    } else {
      if (!added_ok(b)) return false;
      ++j;
    }
  }
  return true;
}

namespace {

/// The grid rule per set of docked nodes, memoised per thread.
struct OpenMemo {
  std::uint64_t model = 0;
  std::unordered_map<std::uint32_t, std::uint64_t> open;
};

}  // namespace

std::uint64_t PartialOrder::open_for(std::uint32_t docked) const {
  thread_local OpenMemo memo;
  if (memo.model != m_.serial()) {
    memo.open.clear();
    memo.model = m_.serial();
  }
  auto [it, fresh] = memo.open.try_emplace(docked, 0);
  if (fresh) it->second = m_.open_sites_for(docked);
  return it->second;
}

bool PartialOrder::cluster_qualifies(const Decoded& d, std::uint64_t open, int cluster) const {
  const std::uint64_t mine = cluster_sites_[static_cast<std::size_t>(cluster)];
  // (b) No new arrival: HearRecruitment at one of its sites is disabled and
  // stays so whatever other clusters do (a face of the cluster changes only
  // by the cluster's own steps, and a closed site never opens again).
  for (std::uint64_t rest = mine; rest; rest &= rest - 1) {
    const int s = std::countr_zero(rest);
    if (recruits(m_.site(d, s).face) && ((open >> s) & 1u)) return false;
  }
  // (e) The grid rule: no robot docking at another cluster's site can close
  // one of its open sites (open sites only ever close, so the largest set
  // of such robots decides).
  const std::uint32_t present = m_.present_nodes(d);
  if ((open_for(present | docks_elsewhere_[static_cast<std::size_t>(cluster)]) & mine) != (open & mine)) return false;
  // (c) No face of the cluster can be opened: the core's Decide and its
  // organism info open exactly the faces that accept Open (organism_robot.cpp,
  // open_due_faces), whatever the count, so no robot outside the cluster
  // writes its faces.
  for (std::uint64_t rest = mine; rest; rest &= rest - 1) {
    const int s = std::countr_zero(rest);
    if (m_.tabulated_face_step(m_.site(d, s).face, FaceEvent::Open, {}).handled) return false;
  }
  return true;
}

void PartialOrder::candidates(const Decoded& d, std::uint64_t open, const std::vector<Label>& labels,
                              const std::vector<std::uint64_t>& successors, std::vector<std::vector<int>>& out) const {
  out.clear();
  if (!unsupported_.empty() || labels.empty()) return;
  const auto w = static_cast<std::size_t>(m_.words());
  const std::size_t clusters = cluster_sites_.size();
  // Per cluster: its enabled steps, or poisoned when one of its steps (or a
  // step at one of its sites) may not go into an ample set.
  std::vector<std::vector<int>> steps(clusters);
  std::vector<bool> poisoned(clusters, false);
  std::vector<int> cluster(labels.size(), -1);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const std::uint64_t* next = &successors[i * w];
    // A step that changes nothing (a lost copy of a repeated message) is
    // left out: removing self-loops keeps every reachable state and
    // violation; the state is expanded fully when nothing else is enabled.
    if (std::equal(next, next + w, d.words.begin())) continue;
    const Label& l = labels[i];
    const int k = cluster_of_step(l);
    if (k < 0 && l.kind == StepKind::Recover && in_pool(m_.free_robot(l.actor))) {
      // A robot recovering away from any cell reads and writes only its own
      // record: independent of every cluster's steps.
      continue;
    }
    if (k < 0) {
      // Whose fields does it touch? HearRecruitment and a face event are at
      // l.site; a robot's step at its site; StartRecruitment at its robot's
      // faces (one cluster); ReceiveInfo also writes the child's faces.
      int home = -1;
      if (is_free_kind(l.kind) && l.kind != StepKind::HearRecruitment) {
        const FreeRobot& f = m_.free_robot(l.actor);
        if (f.present && has_site(f)) home = cluster_of_site_[f.site];
      } else if (l.site < m_.sites().size()) {
        home = cluster_of_site_[l.site];
      }
      if (home >= 0) poisoned[static_cast<std::size_t>(home)] = true;
      if (l.kind == StepKind::ReceiveInfo) {
        for (Side side : organisms::kAllSides) {
          const int t = m_.face_site(static_cast<NodeId>(l.actor), side);
          if (t >= 0) poisoned[static_cast<std::size_t>(cluster_of_site_[static_cast<std::size_t>(t)])] = true;
        }
      }
      // Not attributable to one cluster: no cluster may leave it out.
      if (home < 0 && l.kind != StepKind::HearRecruitment) return;
      continue;
    }
    cluster[i] = k;
    steps[static_cast<std::size_t>(k)].push_back(static_cast<int>(i));
  }
  std::vector<int> order;
  for (std::size_t k = 0; k < clusters; ++k) {
    if (!poisoned[k] && !steps[k].empty()) order.push_back(static_cast<int>(k));
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return steps[static_cast<std::size_t>(a)].size() < steps[static_cast<std::size_t>(b)].size();
  });
  for (int k : order) {
    auto& mine = steps[static_cast<std::size_t>(k)];
    if (!cluster_qualifies(d, open, k)) continue;
    bool ok = true;
    for (int i : mine) {
      if (!writes_inside(d, &successors[static_cast<std::size_t>(i) * w], k)) { ok = false; break; }
    }
    if (ok) out.push_back(mine);
  }
}

}  // namespace morphcheck::model
