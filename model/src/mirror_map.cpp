#include "morphcheck/model/mirror_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <stdexcept>

namespace morphcheck::model {

namespace {

Side mirrored(Side side) {
  switch (side) {
    case Side::Back: return Side::Back;
    case Side::Left: return Side::Right;
    case Side::Right: return Side::Left;
  }
  return side;
}

organisms::Cell reflected(organisms::Cell c) { return {-c.x, c.y}; }

}  // namespace

std::vector<NodeId> mirror_node_map(const organisms::Tree& tree) {
  std::vector<NodeId> map(tree.size(), organisms::kNoNode);
  // Pair a node with its mirror node and descend: back with back, left with
  // the mirror's right, right with the mirror's left.
  std::function<bool(NodeId, NodeId)> pair = [&](NodeId a, NodeId b) {
    map[a] = b;
    for (Side side : organisms::kAllSides) {
      const NodeId ca = tree.child(a, side);
      const NodeId cb = tree.child(b, mirrored(side));
      if ((ca == organisms::kNoNode) != (cb == organisms::kNoNode)) return false;
      if (ca != organisms::kNoNode && !pair(ca, cb)) return false;
    }
    return true;
  };
  if (!pair(organisms::Tree::root(), organisms::Tree::root())) return {};
  return map;
}

MirrorMap::MirrorMap(const AbstractModel& model) : model_(model) {
  const Instance& inst = model.instance();
  const organisms::Tree& tree = inst.target;
  if (inst.protocol.strategy != Strategy::MultipleEntries) {
    why_not_ = "single entry recruits in recruitmentNodeList's order, which takes left branches before right ones: "
               "the mirror image of a run is not a run";
    return;
  }
  if (inst.protocol.mutation == Mutation::WrongBranch) {
    why_not_ = "the planted wrong-branch bug hands a child the next sibling's branch in the order back, left, right, "
               "which the mirror image reverses";
    return;
  }
  node_ = mirror_node_map(tree);
  if (node_.empty()) {
    why_not_ = fmt::format("the shape {} is not its own mirror image", tree.sequence());
    return;
  }
  bool identity = true;
  for (std::size_t n = 0; n < node_.size(); ++n) identity = identity && node_[n] == n;
  if (identity) {
    why_not_ = "the shape has no left or right branch: its mirror map is the identity, nothing to reduce";
    return;
  }
  // Sites: (recruiter, side) -> (its mirror node, the mirrored side), which
  // must be a candidate site with the reflected cells.
  const std::vector<Site>& sites = model.sites();
  site_.assign(sites.size(), -1);
  for (std::size_t s = 0; s < sites.size(); ++s) {
    const Site& a = sites[s];
    const int t = model.find_site(node_[a.recruiter], mirrored(a.side));
    if (t < 0) {
      why_not_ = fmt::format("candidate site {} of robot {} has no mirror site", organisms::side_name(a.side),
                             tree.display_name(a.recruiter));
      return;
    }
    const Site& b = sites[static_cast<std::size_t>(t)];
    const NodeId child_image = a.child == organisms::kNoNode ? organisms::kNoNode : node_[a.child];
    if (b.child != child_image || b.geometry.cell != reflected(a.geometry.cell) ||
        b.geometry.approach != reflected(a.geometry.approach)) {
      why_not_ = fmt::format("candidate site {} of robot {} is not the reflection of its mirror site",
                             organisms::side_name(a.side), tree.display_name(a.recruiter));
      return;
    }
    site_[s] = t;
  }
  if (!model.sync_fields_.empty()) {
    why_not_ = "the state holds per-robot sync bits (single entry, bus-loss)";
    return;
  }
  // Free robots: the same record at the mirrored site.
  free_.assign(static_cast<std::size_t>(model.free_codes()), 0);
  for (int c = 1; c < model.free_codes(); ++c) {
    FreeRobot f = model.free_robot(static_cast<std::uint16_t>(c));
    if (has_site(f)) f.site = static_cast<std::uint8_t>(site_[f.site]);
    try {
      free_[static_cast<std::size_t>(c)] = model.free_code(f);
    } catch (const std::logic_error&) {
      why_not_ = fmt::format("the free-robot record \"{}\" at a site has no mirror record in the codebook",
                             describe_free_state(f));
      return;
    }
  }
}

void MirrorMap::apply(const std::uint64_t* state, std::uint64_t* out) const {
  if (!why_not_.empty()) throw std::logic_error("MirrorMap::apply on an instance without mirror symmetry: " + why_not_);
  Decoded d;
  model_.decode(state, d);
  std::fill(out, out + model_.words(), 0);
  for (std::size_t s = 0; s < site_.size(); ++s) {
    StateCodec::set(out, model_.site_fields_[static_cast<std::size_t>(site_[s])], d.site_code[s]);
  }
  // Counter abstraction: the slots are the sorted multiset of codes (largest
  // first, empty slots 0 last), so the images are sorted again.
  std::array<std::uint16_t, kMaxFreeSlots> codes{};
  const int slots = model_.free_slots();
  for (int i = 0; i < slots; ++i) codes[static_cast<std::size_t>(i)] = free_[d.free_code[static_cast<std::size_t>(i)]];
  std::sort(codes.begin(), codes.begin() + slots, std::greater<>());
  model_.store_free_codes(out, codes.data());
}

}  // namespace morphcheck::model
