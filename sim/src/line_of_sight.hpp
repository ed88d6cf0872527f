#pragma once
#include <box2d/box2d.h>

#include "world_state.hpp"

namespace morphcheck::sim {

/// True when nothing but bodies a and b (either may be kNoBody) lies on the
/// segment from p to q: robots, the socket and the walls occlude IR.
bool clear_line(const b2World& world, b2Vec2 p, b2Vec2 q, BodyId a, BodyId b);

}  // namespace morphcheck::sim
