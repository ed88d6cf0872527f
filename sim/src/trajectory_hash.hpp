#pragma once
#include "world_state.hpp"

namespace morphcheck::sim {

/// Adds the world after one control step to its trajectory hash: every
/// body's pose quantised to 0.1 mm and 0.1 mrad (so that the hash speaks of
/// the trajectory, not of the last bits of a float) and its lock states.
void hash_step(WorldState& w);

}  // namespace morphcheck::sim
