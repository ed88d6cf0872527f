#include "morphcheck/model/abstract_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>

#include "morphcheck/organisms/assembly_order.hpp"

namespace morphcheck::model {

namespace {

std::uint32_t site_key(const SiteState& s) {
  return static_cast<std::uint32_t>(s.face.status) | (std::uint32_t{s.face.beacon} << 3) |
         (std::uint32_t{s.in_range_pending} << 4) | (std::uint32_t{s.ready_pending} << 5) |
         (static_cast<std::uint32_t>(s.child) << 6);
}
constexpr std::uint32_t kSiteKeys = 1u << 9;

std::uint32_t free_key(const FreeRobot& f) {
  return std::uint32_t{f.present} | (static_cast<std::uint32_t>(f.robot.state) << 1) |
         (std::uint32_t{f.robot.granted} << 4) | (std::uint32_t{f.robot.releasing} << 5) |
         (std::uint32_t{f.locked} << 6) | (std::uint32_t{f.dead} << 7) | (static_cast<std::uint32_t>(f.spot) << 8) |
         (std::uint32_t{f.site} << 10);
}
constexpr std::uint32_t kFreeKeys = 1u << 16;

std::uint64_t next_serial() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

}  // namespace

AbstractModel::AbstractModel(Instance instance)
    : instance_(std::move(instance)), serial_(next_serial()), layout_(instance_.target, instance_.grid),       plan_(instance_.order.empty() ? SingleEntryPlan::of(instance_.target)
                                    : SingleEntryPlan::of_order(instance_.target, instance_.order)) {
  const std::size_t n = instance_.target.size();
  if (!instance_.order.empty()) {
    if (instance_.protocol.strategy != Strategy::SingleEntry) throw ModelError("an assembly order applies to the single-entry strategy only");
    if (const auto problem = organisms::order_problem(instance_.target, instance_.order)) {
      throw ModelError(fmt::format("not an assembly order of this shape: {}", *problem));
    }
  }
  if (n > 32) throw ModelError(fmt::format("the checker handles organisms of at most 32 robots, this one has {}", n));
  if (instance_.free_cap != 0 && (instance_.free_cap < kMinFreeCap || instance_.free_cap > kMaxFreeCap)) {
    throw ModelError(fmt::format("--cap must be between {} and {}, got {}", kMinFreeCap, kMaxFreeCap, instance_.free_cap));
  }
  if (instance_.free_cap != 0) instance_.free_robots = instance_.free_cap;  // c robots flocking: "c or more"
  if (instance_.free_robots < 1 || instance_.free_robots > kMaxFreeRobots) {
    throw ModelError(fmt::format("--free-robots must be between 1 and {}, got {}", kMaxFreeRobots, instance_.free_robots));
  }
  build_face_table();
  build_sites();
  std::vector<organisms::SiteGeometry> geometry;
  for (const Site& s : sites_) geometry.push_back(s.geometry);
  world_ = World(instance_.world, geometry, instance_.stalled_keep_cell);
  build_codebooks();
  for (NodeId node = 1; node < n; ++node) target_nodes_ |= 1u << node;
  for (std::size_t s = 0; s < sites_.size(); ++s) site_fields_.push_back(codec_.add(site_book_.size() - 1));
  const bool tracks_sync = instance_.protocol.strategy == Strategy::SingleEntry &&
                           instance_.protocol.variant == Variant::Paper && instance_.faults.bus_loss;
  if (tracks_sync) {
    for (std::size_t i = 0; i < n; ++i) sync_fields_.push_back(codec_.add(1));
  }
  if (instance_.free_cap == 0) {
    try {
      free_groups_.push_back(codec_.add_group(free_book_.size(), free_slots()));
    } catch (const std::length_error&) {
      // Bad input, not an internal failure: refused before any search (exit 2).
      throw ModelError(fmt::format("{} free robots do not fit the state encoding of this instance: {} slots of {} local "
                                   "states each pass one 64-bit word; use fewer free robots (-k) or fewer faults",
                                   instance_.free_robots, free_slots(), free_book_.size()));
    }
  } else {
    // Any K: as many slots as the state vector holds, a word's worth per group.
    int per_word = 0;
    for (std::uint64_t max = 1; max <= (~std::uint64_t{0} >> 1) / free_book_.size(); max *= free_book_.size()) ++per_word;
    while (capped_slots_ < kMaxFreeSlots) {
      const int count = std::min(per_word, kMaxFreeSlots - capped_slots_);
      StateCodec trial = codec_;
      try {
        trial.add_group(free_book_.size(), count);
      } catch (const std::length_error&) {
        break;
      }
      free_groups_.push_back(codec_.add_group(free_book_.size(), count));
      capped_slots_ += count;
    }
    if (capped_slots_ < 2 * instance_.free_cap) {
      throw ModelError(fmt::format("the capped model of any K does not fit this shape's state vector ({} free-robot slots)",
                                   capped_slots_));
    }
  }
  for (std::size_t s = 0; s < sites_.size(); ++s) {
    const NodeId child = sites_[s].child;
    const bool docks_here = child != organisms::kNoNode && node_site_[child] == static_cast<int>(s);
    site_child_bit_.push_back(docks_here ? 1u << child : 0u);
  }
}

void AbstractModel::build_face_table() {
  constexpr int kStatuses = static_cast<int>(FaceStatus::Filled) + 1;
  face_table_.resize(face_table_index(Face{FaceStatus::Filled, true}, FaceEvent{kFaceEvents - 1}, FaceInput{true, true}) + 1);
  for (int status = 0; status < kStatuses; ++status) {
    for (int beacon = 0; beacon < 2; ++beacon) {
      for (int event = 0; event < kFaceEvents; ++event) {
        for (int flags = 0; flags < 4; ++flags) {
          const Face face{static_cast<FaceStatus>(status), beacon != 0};
          const FaceInput input{(flags & 2) != 0, (flags & 1) != 0};
          const auto ev = static_cast<FaceEvent>(event);
          face_table_[face_table_index(face, ev, input)] = face_step(instance_.protocol, face, ev, input);
        }
      }
    }
  }
}

int AbstractModel::find_site(NodeId recruiter, Side side) const {
  return recruiter < node_face_site_.size() ? node_face_site_[recruiter][static_cast<int>(side)] : -1;
}

void AbstractModel::build_sites() {
  const organisms::Tree& tree = instance_.target;
  const std::size_t n = tree.size();
  node_site_.assign(n, -1);
  node_sequence_.assign(n, {});
  node_identity_.assign(n, organisms::kNoNode);
  node_handover_count_.assign(n, 0);
  node_branches_.assign(n, {});
  node_face_site_.assign(n, {-1, -1, -1});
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
    node_face_site_[recruiter][static_cast<int>(side)] = s;
    if (site.child != organisms::kNoNode && node_site_[site.child] < 0) node_site_[site.child] = s;
    return s;
  };

  if (instance_.protocol.strategy == Strategy::MultipleEntries) {
    // Every robot's sequence follows from its parent's by the core's
    // handover rule, so it is a fixed function of the node: a view into the
    // seed's sequence, kept in node_sequence_[0].
    node_sequence_[0] = tree.sequence();
    std::vector<std::string_view> view(n);
    view[0] = node_sequence_[0];
    for (NodeId d = 1; d < n; ++d) {
      const organisms::Node& node = tree.node(d);
      view[d] = handover(instance_.protocol, view[node.parent], node.side_in_parent);
      node_sequence_[d] = std::string(view[d]);
    }
    for (NodeId c = 0; c < n; ++c) {
      node_branches_[c] = faces_to_open(node_sequence_[c]);
      for (Side side : node_branches_[c]) add_site(c, side);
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
        node_handover_count_[child] = static_cast<int>(j) + 2;
        node_identity_[child] = id_from_info(instance_.protocol, plan_, info_for_child(node_handover_count_[child]));
      }
    }
  }
}

bool AbstractModel::valid_free_record(const FreeRobot& f) const {
  if (!f.present) return f == FreeRobot{};
  const bool hardened = instance_.protocol.variant == Variant::Hardened;
  const bool bodies = world_.has_bodies();
  const Newcomer& r = f.robot;
  if (f.dead && (!instance_.faults.death || r.releasing)) return false;
  if (r.granted && !hardened) return false;
  if (r.releasing && (!hardened || r.state != SwarmState::Recover)) return false;
  if (f.locked && f.spot != Spot::DockingPosition) return false;
  switch (r.state) {
    case SwarmState::Flocking:  // also the canonical dead body pushed out of the way
      return f.site == 0 && f.spot == Spot::Away && !r.granted;
    case SwarmState::LocateBeacon:
      return f.spot == Spot::Away && !r.granted && !f.dead;
    case SwarmState::Alignment:
      // A dead robot at the approach cell matters only where bodies do.
      return f.spot == Spot::Approach && (!f.dead || bodies);
    case SwarmState::Docking:
      return f.spot == Spot::DockingPosition && r.granted == hardened;
    case SwarmState::Recover:
      if (r.granted) return false;
      if (f.spot == Spot::Away) return !f.dead && (r.releasing || f.site == 0);
      return bodies && instance_.stalled_keep_cell;
  }
  return false;
}

void AbstractModel::build_codebooks() {
  const bool paper = instance_.protocol.variant == Variant::Paper;
  // Sites: code 0 is a closed face, so a fresh state has all-zero site fields.
  site_book_.push_back(SiteState{});
  const std::vector<FaceStatus> open_statuses =
      paper ? std::vector{FaceStatus::Broadcasting, FaceStatus::Paused} : std::vector{FaceStatus::Broadcasting, FaceStatus::Reserved};
  for (FaceStatus st : open_statuses) {
    for (int ir = 0; ir < 2; ++ir) {
      for (int dr = 0; dr < 2; ++dr) {
        // Hardened: a stale MSG-DockingReady matters only to a reserved face
        // (its grant token is void once the face is open again).
        if (!paper && dr && st != FaceStatus::Reserved) continue;
        site_book_.push_back(SiteState{Face{st, true}, ir != 0, dr != 0, ChildPhase::None});
      }
    }
  }
  std::vector<ChildPhase> phases{ChildPhase::AwaitInfo, ChildPhase::Informed, ChildPhase::Phantom};
  if (paper && instance_.faults.bus_loss) phases.push_back(ChildPhase::InfoLost);
  for (int beacon = 0; beacon < (instance_.protocol.mutation == Mutation::BeaconStaysOn ? 2 : 1); ++beacon) {
    for (ChildPhase p : phases) site_book_.push_back(SiteState{Face{FaceStatus::Filled, beacon != 0}, false, false, p});
  }
  site_index_.assign(kSiteKeys, 0xff);
  std::vector<std::uint32_t> cores;  // face and child phase, as site_key packs them
  for (std::size_t i = 0; i < site_book_.size(); ++i) {
    site_index_[site_key(site_book_[i])] = static_cast<std::uint8_t>(i);
    const SiteState& st = site_book_[i];
    const std::uint32_t core = site_key(SiteState{st.face, false, false, st.child});
    auto it = std::find(cores.begin(), cores.end(), core);
    if (it == cores.end()) it = cores.insert(cores.end(), core);
    site_core_.push_back(static_cast<std::uint8_t>(it - cores.begin()));
    site_has_robot_.push_back(st.face.status == FaceStatus::Filled && st.child != ChildPhase::Phantom);
    site_inert_.push_back(st.face.status == FaceStatus::Closed ||
                          (st.face.status == FaceStatus::Filled && st.child != ChildPhase::AwaitInfo));
  }

  // Free robots: code 0 is an empty slot, so sorting largest first puts the
  // robots before the empty slots. Every record the variant, world and
  // faults can produce gets a code; nothing else does.
  free_book_.push_back(FreeRobot{});
  auto add = [&](const FreeRobot& f) {
    if (valid_free_record(f) && std::find(free_book_.begin(), free_book_.end(), f) == free_book_.end()) free_book_.push_back(f);
  };
  constexpr SwarmState kStates[] = {SwarmState::Flocking, SwarmState::Recover, SwarmState::LocateBeacon,
                                    SwarmState::Alignment, SwarmState::Docking};
  constexpr Spot kSpots[] = {Spot::Away, Spot::Approach, Spot::DockingPosition};
  for (int dead = 0; dead < 2; ++dead) {
    for (std::size_t s = 0; s < std::max<std::size_t>(1, sites_.size()); ++s) {
      for (SwarmState st : kStates) {
        for (Spot spot : kSpots) {
          for (int flags = 0; flags < 8; ++flags) {
            FreeRobot f{true, Newcomer{st, (flags & 1) != 0, (flags & 2) != 0}, static_cast<std::uint8_t>(s), spot,
                        (flags & 4) != 0, dead != 0};
            if (!has_site(f)) f.site = 0;
            add(f);
          }
        }
      }
    }
  }
  flocking_code_ = 1;  // the first record added: Flocking, away
  free_index_.assign(kFreeKeys, 0xffff);
  for (std::size_t i = 0; i < free_book_.size(); ++i) free_index_[free_key(free_book_[i])] = static_cast<std::uint16_t>(i);
  if (instance_.faults.death) dead_away_code_ = free_code(FreeRobot{true, Newcomer{}, 0, Spot::Away, false, true});
}

std::uint16_t AbstractModel::free_code(const FreeRobot& f) const {
  FreeRobot canonical = f;
  if (!has_site(f)) canonical.site = 0;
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
  std::array<std::uint16_t, kMaxFreeSlots> codes{};
  for (int k = 0; k < instance_.free_robots; ++k) codes[static_cast<std::size_t>(k)] = flocking_code_;
  store_free_codes(out, codes.data());
}

void AbstractModel::store_free_codes(std::uint64_t* words, const std::uint16_t* codes) const {
  for (const FieldGroup& g : free_groups_) {
    StateCodec::set_group(words, g, codes);
    codes += g.count;
  }
}

void AbstractModel::decode(const std::uint64_t* words, Decoded& out) const {
  std::copy(words, words + codec_.words(), out.words.begin());
  for (std::size_t s = 0; s < site_fields_.size(); ++s) {
    const auto code = static_cast<std::uint8_t>(StateCodec::get(words, site_fields_[s]));
    out.site_code[s] = code;
    out.site_core[s] = site_core_[code];
  }
  std::uint16_t* codes = out.free_code.data();
  for (const FieldGroup& g : free_groups_) {
    StateCodec::get_group(words, g, codes);
    codes += g.count;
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

bool AbstractModel::in_organism(const Decoded& d, NodeId node) const {
  if (node == organisms::Tree::root()) return true;
  const int s = node_site_[node];
  if (s < 0 || !site_has_robot_[d.site_code[s]]) return false;
  for (int i = 0; i < free_slots(); ++i) {
    const FreeRobot& f = free_book_[d.free_code[i]];
    if (f.locked && f.site == s) return false;  // latched, but its controller has not noticed
  }
  return true;
}

OrganismRobot AbstractModel::organism_robot(const Decoded& d, NodeId node, int count) const {
  OrganismRobot r;
  for (Side side : organisms::kAllSides) {
    const int t = node_face_site_[node][static_cast<int>(side)];
    if (t >= 0) r.face(side) = site(d, t).face;
  }
  r.informed = node == organisms::Tree::root() ||
               (node_site_[node] >= 0 && site(d, node_site_[node]).child == ChildPhase::Informed);
  if (!r.informed) return r;
  if (instance_.protocol.strategy == Strategy::SingleEntry) {
    r.id = node_identity_[node];
    // A robot that missed a MSG-NewRobotAttached lags; any lag behaves the
    // same, since every entry before the organism's count is already done.
    r.count = count - static_cast<int>((d.out_of_sync >> node) & 1u);
  } else {
    r.sequence = node_sequence_[node];
    r.branches = node_branches_[node];
  }
  return r;
}

std::uint32_t AbstractModel::present_nodes(const Decoded& d) const {
  std::uint32_t present = 1;
  // Branch-free: asked for every state.
  for (std::size_t s = 0; s < sites_.size(); ++s) present |= site_child_bit_[s] & (0u - site_has_robot_[d.site_code[s]]);
  return present;
}

std::uint64_t AbstractModel::geometric_open_sites(std::uint32_t occupied) const {
  organisms::Occupancy grid = organisms::Occupancy::for_layout(layout_);
  for (NodeId node = 0; node < instance_.target.size(); ++node) {
    if (occupied & (1u << node)) grid.occupy(layout_.placement(node).cell);
  }
  std::uint64_t open = 0;
  for (std::size_t s = 0; s < sites_.size(); ++s) {
    if (grid.site_open(sites_[s].geometry)) open |= std::uint64_t{1} << s;
  }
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
