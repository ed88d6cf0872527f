#pragma once
// import_trail for a map of the rules export (rules_trail.cpp).

#include <nlohmann/json.hpp>

#include <string>

#include "morphcheck/promela/export.hpp"

namespace morphcheck::promela::detail {

ImportedTrail import_rules_trail(const checker::ProtocolSystem& system, const nlohmann::json& map, const std::string& spin_output,
                                 properties::PropertyMask properties);

}  // namespace morphcheck::promela::detail
