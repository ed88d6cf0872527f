#include "morphcheck/model/abstract_model.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace morphcheck::model {

namespace {

std::uint32_t site_key(const SiteState& s) {
  return static_cast<std::uint32_t>(s.face.status) | (std::uint32_t{s.face.beacon} << 3) |
         (std::uint32_t{s.in_range_pending} << 4) | (std::uint32_t{s.ready_pending} << 5) |
         (static_cast<std::uint32_t>(s.child) << 6);
}

std::uint32_t free_key(const FreeRobot& f) {
  return std::uint32_t{f.present} | (static_cast<std::uint32_t>(f.robot.state) << 1) |
         (std::uint32_t{f.robot.granted} << 4) | (std::uint32_t{f.robot.releasing} << 5) |
         (std::uint32_t{f.locked} << 6) | (std::uint32_t{f.site} << 8);
}

}  // namespace

AbstractModel::AbstractModel(Instance instance)
    : instance_(std::move(instance)), layout_(instance_.target, instance_.grid), plan_(SingleEntryPlan::of(instance_.target)) {
  const std::size_t n = instance_.target.size();
  if (n > 32) throw ModelError(fmt::format("the checker handles organisms of at most 32 robots, this one has {}", n));
  if (instance_.free_robots < 1 || instance_.free_robots > kMaxFreeRobots) {
    throw ModelError(fmt::format("--free-robots must be between 1 and {}, got {}", kMaxFreeRobots, instance_.free_robots));
  }
  build_sites();
  build_codebooks();
  for (NodeId node = 1; node < n; ++node) target_nodes_ |= 1u << node;
  for (std::size_t s = 0; s < sites_.size(); ++s) site_fields_.push_back(codec_.add(site_book_.size() - 1));
  for (int k = 0; k < instance_.free_robots; ++k) free_fields_.push_back(codec_.add(free_book_.size() - 1));
  const bool tracks_sync = instance_.protocol.strategy == Strategy::SingleEntry &&
                           instance_.protocol.variant == Variant::Paper && instance_.faults.bus_loss;
  if (tracks_sync) {
    for (std::size_t i = 0; i < n; ++i) sync_fields_.push_back(codec_.add(1));
  }
}

int AbstractModel::find_site(NodeId recruiter, Side side) const {
  for (std::size_t s = 0; s < sites_.size(); ++s) {
    if (sites_[s].recruiter == recruiter && sites_[s].side == side) return static_cast<int>(s);
  }
  return -1;
}

void AbstractModel::build_sites() {
  const organisms::Tree& tree = instance_.target;
  const std::size_t n = tree.size();
  node_site_.assign(n, -1);
  node_sequence_.assign(n, {});
  node_identity_.assign(n, organisms::kNoNode);
  faces_of_node_.assign(n, {});
  auto add_site = [&](NodeId recruiter, Side side) {
    int s = find_site(recruiter, side);
    if (s >= 0) return s;
    if (sites_.size() >= kMaxSites) throw ModelError(fmt::format("more than {} candidate sites", kMaxSites));
    Site site;
    site.recruiter = recruiter;
    site.side = side;
    site.child = tree.child(recruiter, side);
    site.geometry = organisms::site_geometry(layout_.placement(recruiter), side);
    sites_.push_back(site);
    s = static_cast<int>(sites_.size() - 1);
    if (site.child != organisms::kNoNode && node_site_[site.child] < 0) node_site_[site.child] = s;
    return s;
  };

  if (instance_.protocol.strategy == Strategy::MultipleEntries) {
    // Every robot's sequence follows from its parent's by the core's
    // handover rule, so it is a fixed function of the node.
    node_sequence_[0] = tree.sequence();
    for (NodeId d = 1; d < n; ++d) {
      const organisms::Node& node = tree.node(d);
      node_sequence_[d] = handover(instance_.protocol, node_sequence_[node.parent], node.side_in_parent);
    }
    for (NodeId c = 0; c < n; ++c) {
      for (Side side : faces_to_open(node_sequence_[c])) faces_of_node_[c].push_back(add_site(c, side));
    }
    return;
  }
  // Single entry: walk recruitmentNodeList in order; the newcomer on entry j
  // takes its ID from the count the recruiter hands over, j + 2.
  node_identity_[0] = plan_.sorted.front();
  for (std::size_t j = 0; j < plan_.recruitment.size(); ++j) {
    const auto& entry = plan_.recruitment[j];
    for (NodeId c = 0; c < n; ++c) {
      if (node_identity_[c] != entry.recruiter) continue;
      add_site(c, entry.side);
      const NodeId child = tree.child(c, entry.side);
      if (child != organisms::kNoNode && node_identity_[child] == organisms::kNoNode) {
        node_identity_[child] = id_from_info(instance_.protocol, plan_, info_for_child(static_cast<int>(j) + 2));
      }
    }
  }
}

void AbstractModel::build_codebooks() {
  const bool paper = instance_.protocol.variant == Variant::Paper;
  // Sites: code 0 is a closed face, so a fresh state has all-zero site fields.
  site_book_.push_back(SiteState{});
  const std::vector<FaceStatus> open_statuses =
      paper ? std::vector{FaceStatus::Broadcasting, FaceStatus::Paused} : std::vector{FaceStatus::Broadcasting, FaceStatus::Reserved};
  for (FaceStatus st : open_statuses) {
    for (int ir = 0; ir < (paper ? 2 : 1); ++ir) {
      for (int dr = 0; dr < (paper ? 2 : 1); ++dr) {
        site_book_.push_back(SiteState{Face{st, true}, ir != 0, dr != 0, ChildPhase::None});
      }
    }
  }
  std::vector<ChildPhase> phases{ChildPhase::AwaitInfo, ChildPhase::Informed};
  if (paper) phases.push_back(ChildPhase::Phantom);
  if (paper && instance_.faults.bus_loss) phases.push_back(ChildPhase::InfoLost);
  for (int beacon = 0; beacon < (instance_.protocol.mutation == Mutation::BeaconStaysOn ? 2 : 1); ++beacon) {
    for (ChildPhase p : phases) site_book_.push_back(SiteState{Face{FaceStatus::Filled, beacon != 0}, false, false, p});
  }
  site_index_.assign(1u << 9, 0xff);
  for (std::size_t i = 0; i < site_book_.size(); ++i) {
    site_index_[site_key(site_book_[i])] = static_cast<std::uint8_t>(i);
    const SiteState& st = site_book_[i];
    site_has_robot_.push_back(st.face.status == FaceStatus::Filled && st.child != ChildPhase::Phantom);
    site_inert_.push_back(st.face.status == FaceStatus::Closed ||
                          (st.face.status == FaceStatus::Filled && st.child != ChildPhase::AwaitInfo));
  }

  // Free robots: code 0 is an empty slot, so sorting largest first puts the
  // robots before the empty slots.
  free_book_.push_back(FreeRobot{});
  free_book_.push_back(FreeRobot{true, Newcomer{SwarmState::Flocking}, 0, false});
  flocking_code_ = 1;
  free_book_.push_back(FreeRobot{true, Newcomer{SwarmState::Recover}, 0, false});
  for (std::size_t s = 0; s < sites_.size(); ++s) {
    const auto site = static_cast<std::uint8_t>(s);
    free_book_.push_back(FreeRobot{true, Newcomer{SwarmState::LocateBeacon}, site, false});
    free_book_.push_back(FreeRobot{true, Newcomer{SwarmState::Alignment}, site, false});
    if (!paper) free_book_.push_back(FreeRobot{true, Newcomer{SwarmState::Alignment, true, false}, site, false});
    free_book_.push_back(FreeRobot{true, Newcomer{SwarmState::Docking, !paper, false}, site, false});
    free_book_.push_back(FreeRobot{true, Newcomer{SwarmState::Docking, !paper, false}, site, true});
    if (!paper) free_book_.push_back(FreeRobot{true, Newcomer{SwarmState::Recover, false, true}, site, false});
  }
  free_index_.assign(1u << 16, 0xffff);
  for (std::size_t i = 0; i < free_book_.size(); ++i) free_index_[free_key(free_book_[i])] = static_cast<std::uint16_t>(i);
}

std::uint16_t AbstractModel::free_code(const FreeRobot& f) const {
  FreeRobot canonical = f;
  if (!has_site(f.robot) && !f.locked) canonical.site = 0;
  const std::uint16_t code = free_index_[free_key(canonical)];
  if (code == 0xffff) {
    throw std::logic_error(fmt::format("free robot state '{}' is not in the model's codebook", describe_free_state(f)));
  }
  return code;
}

std::uint8_t AbstractModel::site_code(const SiteState& s) const {
  const std::uint8_t code = site_index_[site_key(s)];
  if (code == 0xff) {
    throw std::logic_error(fmt::format("site state ({}, child {}) is not in the model's codebook",
                                       to_string(s.face.status), to_string(s.child)));
  }
  return code;
}

void AbstractModel::initial_state(std::uint64_t* out) const {
  std::fill(out, out + words(), 0);
  for (const Field& f : free_fields_) StateCodec::set(out, f, flocking_code_);
}

void AbstractModel::decode(const std::uint64_t* words, Decoded& out) const {
  std::copy(words, words + codec_.words(), out.words.begin());
  for (std::size_t s = 0; s < site_fields_.size(); ++s) {
    out.site_code[s] = static_cast<std::uint8_t>(StateCodec::get(words, site_fields_[s]));
  }
  for (std::size_t k = 0; k < free_fields_.size(); ++k) {
    out.free_code[k] = static_cast<std::uint16_t>(StateCodec::get(words, free_fields_[k]));
  }
  out.out_of_sync = 0;
  for (std::size_t i = 0; i < sync_fields_.size(); ++i) {
    if (StateCodec::get(words, sync_fields_[i]) != 0) out.out_of_sync |= 1u << i;
  }
}

int AbstractModel::organism_count(const Decoded& d) const {
  int count = 1;
  for (std::size_t s = 0; s < sites_.size(); ++s) count += site(d, static_cast<int>(s)).face.status == FaceStatus::Filled;
  return count;
}

bool AbstractModel::node_present(const Decoded& d, NodeId node) const {
  if (node == organisms::Tree::root()) return true;
  const int s = node_site_[node];
  return s >= 0 && site_has_robot_[d.site_code[s]];
}

std::uint32_t AbstractModel::present_nodes(const Decoded& d) const {
  std::uint32_t present = 1;
  for (std::size_t s = 0; s < sites_.size(); ++s) {
    const NodeId child = sites_[s].child;
    if (child != organisms::kNoNode && node_site_[child] == static_cast<int>(s) && site_has_robot_[d.site_code[s]]) {
      present |= 1u << child;
    }
  }
  return present;
}

std::uint64_t AbstractModel::open_sites(const Decoded& d, GeometryCache& cache) const {
  const std::uint32_t occupied = present_nodes(d);
  const std::size_t way = (occupied * 2654435761u) % GeometryCache::kWays;
  if (cache.key[way] == occupied + 1) return cache.value[way];
  if (const auto it = cache.all.find(occupied); it != cache.all.end()) {
    cache.key[way] = occupied + 1;
    cache.value[way] = it->second;
    return it->second;
  }
  organisms::Occupancy grid = organisms::Occupancy::for_layout(layout_);
  for (NodeId node = 0; node < instance_.target.size(); ++node) {
    if (occupied & (1u << node)) grid.occupy(layout_.placement(node).cell);
  }
  std::uint64_t open = 0;
  for (std::size_t s = 0; s < sites_.size(); ++s) {
    if (grid.site_open(sites_[s].geometry)) open |= std::uint64_t{1} << s;
  }
  cache.all.emplace(occupied, open);
  cache.key[way] = occupied + 1;
  cache.value[way] = open;
  return open;
}

bool AbstractModel::complete(const Decoded& d) const {
  for (NodeId node = 1; node < instance_.target.size(); ++node) {
    const int s = node_site_[node];
    if (s < 0 || site(d, s).child != ChildPhase::Informed) return false;
  }
  return !off_target(d);
}

bool AbstractModel::finished(const Decoded& d) const { return present_nodes(d) == (target_nodes_ | 1u); }

bool AbstractModel::off_target(const Decoded& d) const {
  for (std::size_t s = 0; s < sites_.size(); ++s) {
    if (sites_[s].child != organisms::kNoNode) continue;
    const SiteState& st = site(d, static_cast<int>(s));
    if (st.face.status == FaceStatus::Filled && st.child != ChildPhase::Phantom) return true;
  }
  return false;
}

}  // namespace morphcheck::model
