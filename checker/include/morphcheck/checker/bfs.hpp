#pragma once
// The explicit-state engine: level-synchronous breadth-first search over a
// TransitionSystem, multi-threaded, with results that do not depend on the
// number of threads (same states, same verdicts, same counterexamples).

#include "morphcheck/checker/check_def.hpp"
#include "morphcheck/checker/result.hpp"
#include "morphcheck/checker/transition_system.hpp"

namespace morphcheck::checker {

/// Explores every state reachable from the initial one, or until a limit,
/// and decides each property in def.properties. Shortest counterexamples.
CheckResult breadth_first_search(const TransitionSystem& system, const CheckDef& def);

}  // namespace morphcheck::checker
