#pragma once
// The safety properties of docs/model-semantics.md, "Properties": names, kinds and selection.

#include <cstdint>
#include <string_view>
#include <vector>

namespace morphcheck::properties {

enum class PropertyId : std::uint8_t { NoDoubleDocking, NoOverlap, LockOnSender, ShapeCorrect, BeaconDiscipline, NoDeadlock };
inline constexpr int kPropertyCount = 6;

using PropertyMask = std::uint32_t;
inline constexpr PropertyMask bit(PropertyId p) { return PropertyMask{1} << static_cast<int>(p); }
inline constexpr PropertyMask kAllSafety = (PropertyMask{1} << kPropertyCount) - 1;

struct PropertyInfo {
  PropertyId id;
  std::string_view name;       // as on the command line
  std::string_view kind;       // "safety"
  std::string_view holds_when; // one sentence
};

const std::vector<PropertyInfo>& all_properties();
const PropertyInfo& info(PropertyId p);

/// Parses a comma-separated list of property names, or `all`. Throws
/// std::invalid_argument naming the bad word and the known names.
PropertyMask parse_property_list(std::string_view list);
/// The properties in a mask, in their canonical order.
std::vector<PropertyId> in_mask(PropertyMask mask);

}  // namespace morphcheck::properties
