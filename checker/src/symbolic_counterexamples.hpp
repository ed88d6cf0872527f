#pragma once
// Internal to the checker: the Z3 engine's counterexample searches (BMC,
// and the explicit engine at small K) and the replay that turns a path of
// symbolic states into the explicit engine's counterexample
// (symbolic_counterexamples.cpp).

#include <map>
#include <vector>

#include "morphcheck/checker/result.hpp"
#include "morphcheck/checker/symbolic.hpp"
#include "symbolic_encoding.hpp"

namespace morphcheck::checker {

/// The properties a single step can violate (the others are properties of a state).
inline bool is_step_property(properties::PropertyId p) {
  return p == properties::PropertyId::NoOverlap || p == properties::PropertyId::LockOnSender;
}

/// A violation found: the path's symbolic states, whether its last step is
/// the violation, and its K.
struct BmcHit {
  std::vector<SymbolicState> path;
  bool step = false;
  int k = 0;
};

/// Walks a path on the explicit model: each step must be one of the
/// explicit successors. Throws std::logic_error (the encodings drifted) if not.
Counterexample replay(const model::AbstractModel& m, const std::vector<SymbolicState>& path, properties::PropertyId p,
                      bool ends_with_step);

/// BMC from the initial state to `depth` steps; K fixed (k > 0) or in
/// [1, kMaxFreeRobots] (k == 0). Returns the properties in `wanted` that it
/// finds violated, with their paths and K (with K free: the shortest length,
/// at the smallest K that has it). `seconds` bounds each query,
/// `total_seconds` (0: none) all of them together; a property not decided
/// within either is in `unknown`.
std::map<int, BmcHit> bmc(SymbolicEncoding& enc, int k, int depth, PropertyMask wanted, double seconds, PropertyMask& unknown,
                          int& depth_reached, double total_seconds = 0);

/// The explicit engine at K = 1 .. def.explicit_k on the properties in
/// `open`, within def.time_limit_seconds in all and at most max_states
/// states at each K (0: no limit; def.explicit_search.max_states, when
/// set, bounds it too): each violation it finds, as a path of
/// symbolic states at the first K that has one (the shortest there), for
/// the replay like BMC's.
std::map<int, BmcHit> search_explicitly(const model::AbstractModel& m, const SymbolicDef& def, PropertyMask open,
                                        std::uint64_t max_states, SymbolicStats& zs);

}  // namespace morphcheck::checker
