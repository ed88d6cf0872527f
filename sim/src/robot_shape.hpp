#pragma once
#include <box2d/box2d.h>

namespace morphcheck::sim {

/// How much smaller than the true half side the Box2D polygon is made, in
/// units, so that two bodies pressed together sit flush (see robot_shape.cpp).
float skin_compensation();

/// Gives a body its square fixture: true side `side` units, total mass
/// `mass` (0 for a static body).
void attach_box(b2Body* body, float side, float mass);

}  // namespace morphcheck::sim
