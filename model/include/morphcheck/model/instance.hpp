#pragma once
// One instance to check (model.md §3): a shape, a protocol, K free robots,
// a fault model and the world's physics.

#include "morphcheck/model/faults.hpp"
#include "morphcheck/model/protocol.hpp"
#include "morphcheck/model/world.hpp"
#include "morphcheck/organisms/grid.hpp"
#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::model {

inline constexpr int kMaxFreeRobots = 8;

struct Instance {
  organisms::Tree target;          // the shape to assemble
  ProtocolDef protocol;
  int free_robots = 1;             // K: free robots roaming at once, 1..kMaxFreeRobots
  FaultSet faults;
  organisms::GridOptions grid;
  WorldKind world = WorldKind::Exclusive;  // bodies on the grid (model.md §3), or none
  bool stalled_keep_cell = true;   // exclusive world: a stalled robot keeps its cell until it has recovered
  bool jostling = true;            // two robots aligning or docking at one face may stall each other
};

}  // namespace morphcheck::model
