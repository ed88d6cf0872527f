#pragma once
// Internal to the checker: the visited sets the partial-order reduction's
// cycle proviso asks (docs/checker.md, "Partial-order reduction"). Both the
// search and the counterexample replay must answer with the same set, the
// states of levels 0..d while level d is expanded, so that the replay meets
// exactly the reduced graph the search explored.

#include <cstdint>
#include <limits>
#include <vector>

#include "morphcheck/checker/state_store.hpp"
#include "morphcheck/checker/transition_system.hpp"

namespace morphcheck::checker::detail {

/// The search: the store holds exactly levels 0..d while level d is
/// expanded, and nobody writes it in that phase (find is safe from threads).
class StoreVisited final : public VisitedSet {
 public:
  explicit StoreVisited(const StateStore& store) : store_(store) {}
  bool contains(const std::uint64_t* state) const override { return store_.find(state) >= 0; }

 private:
  const StateStore& store_;
};

/// The replay: a state is visited when the replay has placed it at a level
/// up to `through` (states of the level being built are not yet visited).
/// `Level` is as narrow as the deepest level replayed allows: one byte a
/// slot where four would take half as much again as a compact store.
template <class Level>
class LevelVisited final : public VisitedSet {
 public:
  static constexpr Level kUnseen = std::numeric_limits<Level>::max();
  LevelVisited(const StateStore& store, const std::vector<Level>& level_of, std::uint32_t through)
      : store_(store), level_of_(level_of), through_(through) {}
  bool contains(const std::uint64_t* state) const override {
    const std::int64_t slot = store_.find(state);
    return slot >= 0 && level_of_[static_cast<std::size_t>(slot)] <= through_;
  }

 private:
  const StateStore& store_;
  const std::vector<Level>& level_of_;
  std::uint32_t through_;
};

}  // namespace morphcheck::checker::detail
