#pragma once
// Internal to the model library: what a state's organism part alone
// determines (each site's face and child phase, and the sync bits; not the
// messages in flight, not the free robots), worked out once per organism
// part and memoised per thread. A search meets each organism part in many
// states that differ only in their messages and free robots, and asking
// every robot Decide in each of them was a third of the model's cost.

#include <array>
#include <cstdint>

#include "morphcheck/model/abstract_model.hpp"

namespace morphcheck::model {

/// One organism robot for which the core answers Decide with a start of
/// recruitment, as the successor it makes: the site records it changes.
struct RecruitmentStart {
  NodeId robot = organisms::kNoNode;
  std::uint8_t label_site = 0;  // the site of the first face it opens (the step's label names it)
  std::uint8_t changes = 0;     // how many site records change
  std::array<std::uint8_t, organisms::kSideCount> site{};
  std::array<Face, organisms::kSideCount> face{};  // their new faces
};

struct OrganismFacts {
  static constexpr int kMaxStarts = 4;
  std::uint64_t open = 0;     // AbstractModel::open_sites
  std::uint8_t count = 0;     // robots in the organism as it counts them
  bool complete = false;      // AbstractModel::complete
  bool off_target = false;    // AbstractModel::off_target
  /// False when more robots would start than `start` holds: then the
  /// search asks the core robot by robot (rare: a few informed robots
  /// start at a time).
  bool starts_known = false;
  std::uint8_t starts = 0;
  /// In node order, every robot docked and informed whose Decide is handled,
  /// latched or not: whether it is in organism mode depends on the free
  /// robots, so the caller checks that (StepContext::latched).
  std::array<RecruitmentStart, kMaxStarts> start{};
};

}  // namespace morphcheck::model
