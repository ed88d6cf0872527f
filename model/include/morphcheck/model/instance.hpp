#pragma once
// One instance to check (docs/model-semantics.md, "The world"): a shape, a protocol, K free robots,
// a fault model and the world's physics.

#include <vector>

#include "morphcheck/model/faults.hpp"
#include "morphcheck/model/protocol.hpp"
#include "morphcheck/model/world.hpp"
#include "morphcheck/organisms/grid.hpp"
#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::model {

inline constexpr int kMaxFreeRobots = 8;
/// Any K (`--free-robots any`): the count of free robots in each local
/// state is capped at c, c copies of a state standing for "c or more".
/// Every guard of the model compares a count with 2 at most, so a cap below
/// 2 would blur them (docs/checker.md, "Any K").
inline constexpr int kMinFreeCap = 2;
inline constexpr int kMaxFreeCap = 8;

struct Instance {
  organisms::Tree target;          // the shape to assemble
  ProtocolDef protocol;
  int free_robots = 1;             // K: free robots roaming at once, 1..kMaxFreeRobots
  int free_cap = 0;                // 0: exactly K free robots; c (kMinFreeCap..kMaxFreeCap): any K, counts capped at c
  FaultSet faults;
  organisms::GridOptions grid;
  WorldKind world = WorldKind::Exclusive;  // bodies on the grid (docs/model-semantics.md, "The world"), or none
  bool stalled_keep_cell = true;   // exclusive world: a stalled robot keeps its cell until it has recovered
  /// Single entry: the assembly order the robots' lists follow (every node
  /// once, parent before child); empty: the paper's pre-order.
  std::vector<organisms::NodeId> order;
  bool jostling = true;            // two robots aligning or docking at one face may stall each other
};

/// The same instance with exactly k free robots (no cap): the concrete K
/// that the all-K engines check again or take seeds from.
inline Instance with_free_robots(Instance inst, int k) {
  inst.free_robots = k;
  inst.free_cap = 0;
  return inst;
}

}  // namespace morphcheck::model
