#include "morphcheck/properties/property.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace morphcheck::properties {

const std::vector<PropertyInfo>& all_properties() {
  static const std::vector<PropertyInfo> kProperties{
      {PropertyId::NoDoubleDocking, "no-double-docking", "safety",
       "never two robots docking into or docked at one site"},
      {PropertyId::NoOverlap, "no-overlap", "safety",
       "robots only enter open sites, and no two bodies (organism robots, free robots with a cell, the socket) share a cell"},
      {PropertyId::LockOnSender, "lock-on-sender", "safety",
       "a lock closes only on a robot that sent MSG-DockingReady to that face and holds its docking position"},
      {PropertyId::ShapeCorrect, "shape-correct", "safety",
       "every docked robot is at its target node and holds that node's ID or subtree sequence"},
      {PropertyId::BeaconDiscipline, "beacon-discipline", "safety",
       "beacons are on only at required, open, unfilled sites (single entry: only the current one)"},
      {PropertyId::NoDeadlock, "no-deadlock", "safety",
       "every reachable state short of completion has a successor"},
  };
  return kProperties;
}

const PropertyInfo& info(PropertyId p) { return all_properties().at(static_cast<std::size_t>(p)); }

PropertyMask parse_property_list(std::string_view list) {
  PropertyMask mask = 0;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    std::string_view word = list.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    start = comma == std::string_view::npos ? list.size() + 1 : comma + 1;
    while (!word.empty() && word.front() == ' ') word.remove_prefix(1);
    while (!word.empty() && word.back() == ' ') word.remove_suffix(1);
    if (word.empty()) continue;
    if (word == "all") { mask |= kAllSafety; continue; }
    bool found = false;
    for (const PropertyInfo& p : all_properties()) {
      if (p.name == word) { mask |= bit(p.id); found = true; }
    }
    if (!found) {
      std::string names;
      for (const PropertyInfo& p : all_properties()) names += fmt::format("{}{}", names.empty() ? "" : ", ", p.name);
      throw std::invalid_argument(fmt::format("unknown property '{}': expected all or one of {}", word, names));
    }
  }
  if (mask == 0) throw std::invalid_argument("empty property list: expected all or property names");
  return mask;
}

std::vector<PropertyId> in_mask(PropertyMask mask) {
  std::vector<PropertyId> out;
  for (const PropertyInfo& p : all_properties()) if (mask & bit(p.id)) out.push_back(p.id);
  return out;
}

}  // namespace morphcheck::properties
