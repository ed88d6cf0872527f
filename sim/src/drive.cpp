// Differential drive as wheel-floor impulses (the "top-down car" model):
// each physics step, the wheels push the body towards the commanded forward
// speed and turn rate, and cancel its sideways velocity, each push bounded by
// what friction allows (mu m g dt). A robot held by a wall or another robot
// therefore stalls instead of being teleported through it, and a robot whose
// wheels are still (organism robots, dead robots) brakes to rest, which is
// the floor friction that a world without gravity otherwise lacks.
#include "drive.hpp"

#include <algorithm>

#include "morphcheck/sim/units.hpp"

namespace morphcheck::sim {
namespace {

constexpr float kGravity = 9.81f * kUnitsPerMetre;  // units / s^2

float clamp_abs(float v, float limit) { return std::clamp(v, -limit, limit); }

}  // namespace

void apply_drive(WorldState& w, float dt) {
  const float wheel_base = to_units(w.def.wheel_base_m);
  const float max_wheel = to_units(w.def.max_wheel_speed_mps);
  const float mu = static_cast<float>(w.def.floor_friction);
  for (BodyRecord& r : w.bodies) {
    if (r.socket) continue;
    b2Body* b = r.body;
    const bool moving = !r.dead && !r.stalled && (r.wheels.left_mps != 0.0 || r.wheels.right_mps != 0.0);
    if (!moving && !b->IsAwake()) continue;  // at rest stays at rest, and costs nothing
    float left = 0.0f;
    float right = 0.0f;
    if (moving) {
      left = std::clamp(to_units(r.wheels.left_mps), -max_wheel, max_wheel);
      right = std::clamp(to_units(r.wheels.right_mps), -max_wheel, max_wheel);
    }
    const float target_speed = 0.5f * (left + right);
    const float target_turn = (right - left) / wheel_base;

    const float m = b->GetMass();
    const float traction = mu * m * kGravity * dt;  // largest impulse the floor gives
    const b2Vec2 forward = b->GetWorldVector(b2Vec2(1.0f, 0.0f));
    const b2Vec2 lateral(-forward.y, forward.x);
    const b2Vec2 v = b->GetLinearVelocity();
    const float forward_impulse = clamp_abs(m * (target_speed - b2Dot(v, forward)), traction);
    const float lateral_impulse = clamp_abs(-m * b2Dot(v, lateral), traction);
    b->ApplyLinearImpulseToCenter(forward_impulse * forward + lateral_impulse * lateral, moving);
    const float turn_impulse = clamp_abs(b->GetInertia() * (target_turn - b->GetAngularVelocity()),
                                         traction * 0.5f * wheel_base);
    b->ApplyAngularImpulse(turn_impulse, moving);
  }
}

}  // namespace morphcheck::sim
