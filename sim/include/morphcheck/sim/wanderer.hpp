#pragma once
// A controller that only flocks: the random walk, and the recover skill when
// stalled. No protocol: for benchmarks, tests and scenes that need a swarm.
#include <cstdint>

#include "morphcheck/sim/controller.hpp"
#include "morphcheck/sim/skills.hpp"

namespace morphcheck::sim {

class Wanderer final : public RobotController {
 public:
  struct Options {
    FaceMask beacons = 0;               // faces kept lit
    MessageKind message = 0;            // sent from the front face ...
    std::uint64_t message_period = 0;   // ... every this many steps (0: never)
  };
  Wanderer() = default;
  explicit Wanderer(Options options) : options_(options) {}

  ControlOutput control(const ControlInput& in) override;

 private:
  Options options_;
  RandomWalk walk_;
  StallDetector stall_;
  Recover recover_;
  bool recovering_ = false;
};

}  // namespace morphcheck::sim
