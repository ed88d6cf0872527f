#pragma once
// Rebuilding shortest counterexamples after a search. The visited set keeps
// no parent links (that would cost bytes on every state); instead the search
// is replayed level by level up to the violation depth, with one bit per
// visited-set slot, and the path is found backwards through those levels.

#include <cstdint>
#include <optional>
#include <vector>

#include "morphcheck/checker/result.hpp"
#include "morphcheck/checker/state_store.hpp"
#include "morphcheck/checker/transition_system.hpp"

namespace morphcheck::checker::detail {

/// Where a violation was seen: a state at a BFS depth, and for a step
/// property the violating step out of it.
struct ViolationSite {
  std::uint32_t depth = 0;
  std::vector<std::uint64_t> state;
  std::optional<std::uint64_t> step_label;
  std::vector<std::uint64_t> step_successor;
};

std::vector<Counterexample> rebuild_counterexamples(const TransitionSystem& system, const StateStore& store,
                                                    const std::vector<ViolationSite>& sites, bool reduction = false);

}  // namespace morphcheck::checker::detail
