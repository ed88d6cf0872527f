#pragma once
#include <box2d/box2d.h>

#include "world_state.hpp"

namespace morphcheck::sim {

/// True when no body but a and b (either may be kNoBody) lies on the segment
/// from p to q: robots and the socket occlude IR. Uses w.grid.
bool clear_line(const WorldState& w, b2Vec2 p, b2Vec2 q, BodyId a, BodyId b);

}  // namespace morphcheck::sim
