#include "morphcheck/sim/wanderer.hpp"

namespace morphcheck::sim {

ControlOutput Wanderer::control(const ControlInput& in) {
  ControlOutput out;
  if (recovering_) {
    out.wheels = recover_.step(in.def);
    recovering_ = !recover_.done();
    out.state = "Recover";
  } else {
    out.wheels = walk_.step(in.sensors, in.def, in.rng);
    out.state = "Flocking";
    if (stall_.update(out.wheels, in.sensors)) {
      recover_.start(in.def, in.rng);
      recovering_ = true;
    }
  }
  out.beacons = options_.beacons;
  // Robots take turns by id, so that not all of them send in the same step.
  if (options_.message_period != 0 && (in.step + in.self) % options_.message_period == 0) {
    out.messages.push_back({options_.message, bit(Face::front)});
  }
  return out;
}

}  // namespace morphcheck::sim
