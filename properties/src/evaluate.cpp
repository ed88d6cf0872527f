#include "morphcheck/properties/evaluate.hpp"

#include <fmt/format.h>

#include "morphcheck/model/describe.hpp"

namespace morphcheck::properties {

using model::ChildPhase;
using model::Decoded;
using model::FaceStatus;
using model::FreeRobot;
using model::SwarmState;
using organisms::NodeId;


Evaluator::Evaluator(const model::AbstractModel& model) : m_(model) {
  const organisms::Tree& t = m_.instance().target;
  const std::size_t n = t.size();
  node_data_correct_.assign(n, true);
  same_cell_.assign(n, 0);
  for (NodeId c = 0; c < n; ++c) {
    if (m_.protocol().strategy == model::Strategy::MultipleEntries) {
      node_data_correct_[c] = m_.node_sequence(c) == t.subtree_sequence(c);
    } else {
      node_data_correct_[c] = m_.node_identity(c) == c;
    }
    for (NodeId o = 0; o < n; ++o) {
      if (o != c && m_.layout().placement(o).cell == m_.layout().placement(c).cell) same_cell_[c] |= 1u << o;
    }
    if (m_.instance().grid.socket && m_.layout().placement(c).cell == organisms::kSocketCell) on_socket_ |= 1u << c;
    cells_can_clash_ = cells_can_clash_ || same_cell_[c] != 0 || ((on_socket_ >> c) & 1u);
    all_data_correct_ = all_data_correct_ && node_data_correct_[c];
  }
  build_site_tables();
}

namespace {

/// Each check returns true on a violation and, only when asked, says why:
/// the search asks millions of times, a trace once.
template <class Text>
bool say(std::string* why, Text&& text) {
  if (why) *why = text();
  return true;
}

}  // namespace

bool Evaluator::double_docking(const Decoded& d, std::string* why) const {
  // Only a face some robot is docking into can be doubly docked, and there
  // are at most K such robots: look at them rather than at every face.
  const int k = m_.free_slots();
  for (int i = 0; i < k; ++i) {
    const FreeRobot& f = m_.free_robot(d.free_code[i]);
    if (!f.present || f.robot.state != SwarmState::Docking) continue;
    int docking = 0;
    for (int j = 0; j < k; ++j) {
      const FreeRobot& g = m_.free_robot(d.free_code[j]);
      docking += g.present && g.robot.state == SwarmState::Docking && g.site == f.site;
    }
    const int s = f.site;
    if (docking >= 2) {
      return say(why, [&] { return fmt::format("{} robots are docking into {}", docking, model::site_name(m_, s)); });
    }
    const auto& st = m_.site(d, s);
    if (!f.locked && st.face.status == FaceStatus::Filled && st.child != ChildPhase::Phantom) {
      return say(why, [&] { return fmt::format("a robot is docking into {}, where a robot is already docked", model::site_name(m_, s)); });
    }
  }
  return false;
}

bool Evaluator::overlap(const Decoded& d, std::string* why) const {
  if (bodies_overlap(d, why)) return true;
  if (!cells_can_clash_) return false;
  const organisms::Tree& t = m_.instance().target;
  std::uint32_t present = 0;
  for (NodeId c = 0; c < t.size(); ++c) if (m_.node_present(d, c)) present |= 1u << c;
  for (NodeId c = 0; c < t.size(); ++c) {
    if (!((present >> c) & 1u)) continue;
    if (same_cell_[c] & present) return say(why, [&] { return fmt::format("robot {} shares its cell with another organism robot", t.display_name(c)); });
    if ((on_socket_ >> c) & 1u) return say(why, [&] { return fmt::format("robot {} sits on the power socket's cell", t.display_name(c)); });
  }
  return false;
}

bool Evaluator::bodies_overlap(const Decoded& d, std::string* why) const {
  // Free robots have cells only in the exclusive world.
  const model::World& w = m_.world();
  if (!w.has_bodies()) return false;
  const organisms::Tree& t = m_.instance().target;
  const int k = m_.free_slots();
  for (int i = 0; i < k; ++i) {
    const FreeRobot& f = m_.free_robot(d.free_code[i]);
    // A latched robot is the organism robot of its cell, not yet aware of it.
    const auto cell = f.present && !f.locked ? w.cell(f.site, f.spot) : std::nullopt;
    if (!cell) continue;
    if (m_.instance().grid.socket && *cell == organisms::kSocketCell) {
      return say(why, [&] { return std::string("a free robot stands on the power socket's cell"); });
    }
    for (NodeId c = 0; c < t.size(); ++c) {
      if (m_.node_present(d, c) && m_.layout().placement(c).cell == *cell) {
        return say(why, [&] { return fmt::format("a free robot stands in robot {}'s cell", t.display_name(c)); });
      }
    }
    for (int j = i + 1; j < k; ++j) {
      const FreeRobot& g = m_.free_robot(d.free_code[j]);
      if (!g.present || g.locked || !w.same_cell(f.site, f.spot, g.site, g.spot)) continue;
      // Robots of one site's crowd share its approach cell; nothing else shares.
      if (f.site == g.site && f.spot == model::Spot::Approach && g.spot == model::Spot::Approach) continue;
      return say(why, [&] { return fmt::format("two free robots share cell ({}, {})", cell->x, cell->y); });
    }
  }
  return false;
}

bool Evaluator::shape_error(const Decoded& d, std::string* why) const {
  const organisms::Tree& t = m_.instance().target;
  for (std::size_t s = 0; s < m_.sites().size(); ++s) {
    const auto& st = m_.site(d, static_cast<int>(s));
    if (st.face.status != FaceStatus::Filled || st.child == ChildPhase::Phantom) continue;
    if (st.child == ChildPhase::Misinformed) return say(why, [&] { return misinformed(d, static_cast<int>(s)); });
    if (m_.sites()[s].child == organisms::kNoNode) {
      return say(why, [&] { return fmt::format("a robot docked at {}, which the target shape does not have", model::site_name(m_, static_cast<int>(s))); });
    }
  }
  for (NodeId c = 1; c < t.size() && !all_data_correct_; ++c) {
    const int s = m_.site_of_node(c);
    if (s < 0 || m_.site(d, s).child != ChildPhase::Informed || node_data_correct_[c]) continue;
    if (m_.protocol().strategy == model::Strategy::MultipleEntries) {
      return say(why, [&] { return fmt::format("robot {} holds sequence '{}' but its subtree is '{}'", t.display_name(c), m_.node_sequence(c),
                         t.subtree_sequence(c)); });
    }
    return say(why, [&] { return fmt::format("the robot at node {} took ID {}", t.display_name(c), t.display_name(m_.node_identity(c))); });
  }
  return false;
}

std::string Evaluator::misinformed(const Decoded& d, int s) const {
  // The recruiter handed the organism's count, the new robot included (a
  // recruiter that lags is beyond the model, which stops before its lock).
  const organisms::Tree& t = m_.instance().target;
  const int count = m_.organism_count(d);
  const NodeId id = model::id_from_info(m_.protocol(), m_.plan(), model::info_for_child(count));
  const NodeId child = m_.sites()[static_cast<std::size_t>(s)].child;
  return fmt::format("the robot docked at node {} was handed count {}, from which it takes ID {}, not {}", t.display_name(child),
                     count, id == organisms::kNoNode ? std::string("none") : t.display_name(id), t.display_name(m_.node_identity(child)));
}

bool Evaluator::beacon_error(const Decoded& d, std::uint64_t open, std::string* why) const {
  const bool single = m_.protocol().strategy == model::Strategy::SingleEntry;
  const int count = single ? m_.organism_count(d) : 0;
  for (std::size_t s = 0; s < m_.sites().size(); ++s) {
    const auto& st = m_.site(d, static_cast<int>(s));
    if (!st.face.beacon) continue;
    const model::Site& site = m_.sites()[s];
    auto name = [&] { return model::site_name(m_, static_cast<int>(s)); };
    if (st.face.status == FaceStatus::Filled) return say(why, [&] { return fmt::format("the beacon of {} is still on after the lock", name()); });
    if (site.child == organisms::kNoNode) return say(why, [&] { return fmt::format("the beacon of {} is on, but the target has no robot there", name()); });
    if (!((open >> s) & 1u)) return say(why, [&] { return fmt::format("the beacon of {} is on, but no robot can reach that site any more", name()); });
    if (single) {
      const auto& plan = m_.plan().recruitment;
      const int index = count - 1;
      const bool current = index >= 0 && index < static_cast<int>(plan.size()) &&
                           plan[index].recruiter == site.recruiter && plan[index].side == site.side;
      if (!current) return say(why, [&] { return fmt::format("the beacon of {} is on out of turn", name()); });
    }
  }
  return false;
}

namespace {
constexpr std::uint8_t kBeaconOff = 0;
constexpr std::uint8_t kBeaconWrong = 1;
constexpr std::uint8_t kBeaconOn = 2;
}  // namespace

void Evaluator::build_site_tables() {
  // Each entry is shape_error's and beacon_error's test of one site, as
  // they make it, for every code that site's field can hold.
  const organisms::Tree& t = m_.instance().target;
  const std::size_t sites = m_.sites().size();
  site_codes_ = static_cast<std::size_t>(m_.site_codes());
  shape_error_at_.assign(sites * site_codes_, 0);
  beacon_at_.assign(sites * site_codes_, kBeaconOff);
  // shape_error's second test, of the node docked at a site: is its data wrong?
  std::vector<bool> data_wrong(sites, false);
  for (NodeId c = 1; c < t.size(); ++c) {
    if (const int s = m_.site_of_node(c); s >= 0 && !node_data_correct_[c]) data_wrong[static_cast<std::size_t>(s)] = true;
  }
  for (std::size_t s = 0; s < sites; ++s) {
    const NodeId child = m_.sites()[s].child;
    for (std::size_t code = 0; code < site_codes_; ++code) {
      const model::SiteState& st = m_.site_record(static_cast<int>(code));
      const bool filled = st.face.status == FaceStatus::Filled;
      const bool stray = filled && st.child != ChildPhase::Phantom && child == organisms::kNoNode;
      shape_error_at_[s * site_codes_ + code] =
          stray || st.child == ChildPhase::Misinformed || (data_wrong[s] && st.child == ChildPhase::Informed);
      if (st.face.beacon) beacon_at_[s * site_codes_ + code] = filled || child == organisms::kNoNode ? kBeaconWrong : kBeaconOn;
    }
  }
}

bool Evaluator::shape_error_by_table(const Decoded& d) const {
  const std::uint8_t* row = shape_error_at_.data();
  for (std::size_t s = 0; s < m_.sites().size(); ++s, row += site_codes_) {
    if (row[d.site_code[s]]) return true;
  }
  return false;
}

bool Evaluator::beacon_error_by_table(const Decoded& d, std::uint64_t open) const {
  const bool single = m_.protocol().strategy == model::Strategy::SingleEntry;
  const std::uint8_t* row = beacon_at_.data();
  for (std::size_t s = 0; s < m_.sites().size(); ++s, row += site_codes_) {
    const std::uint8_t b = row[d.site_code[s]];
    if (b == kBeaconOff) continue;
    if (b == kBeaconWrong || !((open >> s) & 1u)) return true;
    // Single entry: whose turn it is needs the organism's count (rare: a
    // beacon is on at one site at a time there).
    if (single) return beacon_error(d, open, nullptr);
  }
  return false;
}

PropertyMask Evaluator::state_violations(const Decoded& d, std::uint64_t open, PropertyMask only) const {
  PropertyMask mask = 0;
  auto wanted = [&](PropertyId p) { return (only & bit(p)) != 0; };
  if (wanted(PropertyId::NoDoubleDocking) && double_docking(d, nullptr)) mask |= bit(PropertyId::NoDoubleDocking);
  if (wanted(PropertyId::NoOverlap) && overlap(d, nullptr)) mask |= bit(PropertyId::NoOverlap);
  if (wanted(PropertyId::ShapeCorrect) && shape_error_by_table(d)) mask |= bit(PropertyId::ShapeCorrect);
  if (wanted(PropertyId::BeaconDiscipline) && beacon_error_by_table(d, open)) mask |= bit(PropertyId::BeaconDiscipline);
  return mask;
}

PropertyMask Evaluator::step_violations(const Decoded&, std::uint64_t open, const model::Label& step) const {
  PropertyMask mask = 0;
  if (step.kind == model::StepKind::Align && !((open >> step.site) & 1u)) mask |= bit(PropertyId::NoOverlap);
  if (step.phantom && step.lock_closed) mask |= bit(PropertyId::LockOnSender);
  return mask;
}

std::string Evaluator::explain(PropertyId p, const Decoded& d, std::uint64_t open, const model::Label* step) const {
  std::string why;
  switch (p) {
    case PropertyId::NoDoubleDocking: double_docking(d, &why); return why;
    case PropertyId::NoOverlap:
      if (step && step_violations(d, open, *step)) {
        return fmt::format("a robot starts docking into {}, which is not open", model::site_name(m_, step->site));
      }
      overlap(d, &why);
      return why;
    case PropertyId::LockOnSender:
      return step ? fmt::format("the lock on {} closed with no robot in its docking position: the organism counts a robot "
                                "that is not there", model::site_name(m_, step->site))
                  : std::string("a lock closed on no robot");
    case PropertyId::ShapeCorrect: shape_error(d, &why); return why;
    case PropertyId::BeaconDiscipline: beacon_error(d, open, &why); return why;
    case PropertyId::NoDeadlock: return "no transition is enabled and the shape is not finished";
  }
  return {};
}

}  // namespace morphcheck::properties
