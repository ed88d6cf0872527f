#pragma once
// Internal to the checker: the breadth-first search over a quotient by a
// symmetry (CheckDef::symmetry), called by breadth_first_search.

#include "morphcheck/checker/check_def.hpp"
#include "morphcheck/checker/result.hpp"
#include "morphcheck/checker/transition_system.hpp"

namespace morphcheck::checker::detail {

/// Searches the quotient of `system` by *def.symmetry and turns each
/// counterexample of the quotient into a run of `system` of the same length.
CheckResult search_quotient(const TransitionSystem& system, const CheckDef& def);

}  // namespace morphcheck::checker::detail
