#include "morphcheck/properties/by_construction.hpp"

#include <unordered_map>
#include <vector>

namespace morphcheck::properties {

using model::AbstractModel;
using model::FaceStatus;
using organisms::NodeId;

namespace {

constexpr std::string_view kOccupancy = "exclusive-world occupancy";

/// Some filled face can show its beacon: a record of the codebook (which
/// holds only what the protocol core can produce) is filled with the beacon on.
bool filled_face_lit(const AbstractModel& m) {
  for (int code = 0; code < m.site_codes(); ++code) {
    const model::SiteState& st = m.site_record(code);
    if (st.face.status == FaceStatus::Filled && st.face.beacon) return true;
  }
  return false;
}

/// Every set of docked target nodes a run can reach (the seed, and each
/// node only after its parent), as masks; empty when there are more than
/// `cap` (the caller then claims nothing).
std::vector<std::uint32_t> docked_sets(const AbstractModel& m, std::size_t cap) {
  const organisms::Tree& t = m.instance().target;
  std::vector<std::uint32_t> out;
  bool overflow = false;
  // Each connected set containing the seed once: add the candidates in
  // order, a node's children becoming candidates after it.
  auto grow = [&](auto&& self, std::uint32_t set, std::vector<NodeId> candidates, std::size_t from) -> void {
    if (overflow) return;
    if (out.size() >= cap) { overflow = true; return; }
    out.push_back(set);
    for (std::size_t i = from; i < candidates.size(); ++i) {
      const NodeId x = candidates[i];
      std::vector<NodeId> next(candidates.begin() + static_cast<std::ptrdiff_t>(i) + 1, candidates.end());
      for (organisms::Side side : organisms::kAllSides) {
        const NodeId c = t.child(x, side);
        if (c != organisms::kNoNode && m.site_of_node(c) >= 0) next.push_back(c);
      }
      self(self, set | (1u << x), next, 0);
    }
  };
  std::vector<NodeId> first;
  for (organisms::Side side : organisms::kAllSides) {
    const NodeId c = t.child(organisms::Tree::root(), side);
    if (c != organisms::kNoNode && m.site_of_node(c) >= 0) first.push_back(c);
  }
  grow(grow, 1u, first, 0);
  if (overflow) out.clear();
  return out;
}

/// No site can close while a robot aligns there, except by a body entering
/// its approach cell (which that robot's body keeps out) or its own child
/// docking: no robot docks into another site's docking cell, and no docking
/// walls an approach cell in. Decided over every reachable set of docked
/// nodes (false when there are too many to try).
bool sites_close_only_by_occupancy(const AbstractModel& m) {
  const auto& sites = m.sites();
  for (std::size_t s = 0; s < sites.size(); ++s) {
    for (std::size_t u = s + 1; u < sites.size(); ++u) {
      if (sites[s].geometry.cell == sites[u].geometry.cell) return false;
    }
  }
  const std::vector<std::uint32_t> sets = docked_sets(m, 1u << 14);
  if (sets.empty()) return false;
  std::unordered_map<std::uint32_t, std::uint64_t> open;
  for (std::uint32_t set : sets) open.emplace(set, m.open_sites_for(set));
  const organisms::Tree& t = m.instance().target;
  for (std::uint32_t set : sets) {
    for (NodeId x = 1; x < t.size(); ++x) {
      if ((set >> x) & 1u || !((set >> t.node(x).parent) & 1u) || m.site_of_node(x) < 0) continue;
      const std::uint64_t closed = open.at(set) & ~open.at(set | (1u << x));
      const organisms::Cell cell = m.layout().placement(x).cell;
      for (std::size_t s = 0; s < sites.size(); ++s) {
        // Only a site whose recruiter is in the organism can have a robot aligning there.
        if (!((closed >> s) & 1u) || !((set >> sites[s].recruiter) & 1u)) continue;
        const bool own_child = static_cast<int>(s) == m.site_of_node(x);
        if (cell != sites[s].geometry.approach && !own_child) return false;
      }
    }
  }
  return true;
}

}  // namespace

std::string_view holds_by(const AbstractModel& m, PropertyId p) {
  if (!m.world().has_bodies()) return {};
  switch (p) {
    case PropertyId::NoDoubleDocking:
      // Two robots in Docking at s would both hold c(s); a robot reaches
      // c(s) only by aligning, which a body in c(s) occludes; docking into
      // a filled face needs its beacon, which no filled face shows.
      return filled_face_lit(m) ? std::string_view{} : kOccupancy;
    case PropertyId::NoOverlap:
      // Free bodies never share a cell (occlusion and blocking), and a
      // robot enters only a site open when it started aligning there, which
      // nothing but bodies can close (above); the target itself is embeddable.
      return m.layout().embeddable() && !filled_face_lit(m) && sites_close_only_by_occupancy(m) ? kOccupancy
                                                                                                : std::string_view{};
    default: return {};
  }
}

std::string_view holds_by_words(std::string_view reason) {
  return reason == kOccupancy ? "the exclusive world's occupancy" : reason;
}

}  // namespace morphcheck::properties
