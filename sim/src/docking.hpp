#pragma once
// The docking units: alignment at a face, the lock's closing and opening
// over docking_steps / undocking_steps, and the weld joint a closed lock is.
#include "morphcheck/sim/controller.hpp"
#include "morphcheck/sim/world.hpp"
#include "world_state.hpp"

namespace morphcheck::sim {

Alignment measure_alignment(const WorldState& w, BodyId newcomer, BodyId body, Face face);

/// A controller's lock or unlock request on one of its faces. A lock on the
/// front looks for a face that the front is aligned at (the robot docks);
/// a lock on another face looks for a robot whose front is aligned there
/// (the robot recruits). Requests that find nothing do nothing.
void request_latch(WorldState& w, BodyId body, const LatchRequest& request);

/// Advances every closing or opening lock by one control step.
void advance_latches(WorldState& w);

bool weld_now(WorldState& w, BodyId body, Face face, BodyId newcomer);
void unweld_now(WorldState& w, BodyId body, Face face);

}  // namespace morphcheck::sim
