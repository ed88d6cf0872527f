#pragma once
#include "world_state.hpp"

namespace morphcheck::sim {

/// Applies one physics step's wheel-floor forces to every robot: the wheels
/// drive towards the commanded speeds and stop sideways sliding, within the
/// traction the floor gives. This is the floor friction of the top-down world.
void apply_drive(WorldState& w, float dt);

}  // namespace morphcheck::sim
