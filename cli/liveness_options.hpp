#pragma once
// The liveness half of `check --property LIST --fairness F`: the two
// liveness names are taken out of the list here, so the properties library
// (which parses the safety names) need not know them, and the liveness
// engine runs after the safety search on the same system.

#include <optional>
#include <string>

#include "morphcheck/checker/check_def.hpp"
#include "morphcheck/checker/liveness.hpp"
#include "morphcheck/checker/protocol_system.hpp"

namespace morphcheck::cli {

struct LivenessSelection {
  std::string safety;          // the rest of the list, for properties::parse_property_list
  bool always_assemblable = false;
  bool eventually_assembled = false;
  checker::Fairness fairness = checker::Fairness::Weak;
  bool any() const { return always_assemblable || eventually_assembled; }
};

/// Splits a --property list; throws InputError for a bad --fairness.
LivenessSelection split_liveness(const std::string& list, const std::string& fairness);
/// The safety mask of the selection: parse_property_list of the rest, or no
/// property when only liveness names were given. Throws InputError.
checker::PropertyMask safety_mask(const LivenessSelection& selection);
/// Runs the liveness engine when the selection asks for it.
std::optional<checker::LivenessResult> run_liveness(const checker::ProtocolSystem& system, const checker::CheckDef& def,
                                                    const LivenessSelection& selection, bool metrics = true);
/// What the liveness engine is asked, from the selection and the search's def.
checker::LivenessDef liveness_def(const LivenessSelection& selection, const checker::CheckDef& def, bool metrics);

inline constexpr const char* kFairnessHelp =
    "Fairness for eventually-assembled: none, weak or strong, per robot and kind of step (docs/checker.md)";

}  // namespace morphcheck::cli
