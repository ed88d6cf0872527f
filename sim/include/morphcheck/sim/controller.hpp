#pragma once
// The interface between the physical world and a robot's controller. A
// controller is called once per control period with the robot's sensor
// readings and returns what the robot does until the next call: the seam at
// which the protocol controller (built on the robot facade of model/) plugs in.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "morphcheck/sim/faces.hpp"
#include "morphcheck/sim/ids.hpp"
#include "morphcheck/sim/ir_message.hpp"
#include "morphcheck/sim/sensor_readings.hpp"
#include "morphcheck/sim/sim_def.hpp"

namespace morphcheck::sim {

struct WheelSpeeds {
  double left_mps = 0.0;
  double right_mps = 0.0;
};

/// A request to a face's docking unit.
struct LatchRequest {
  enum class Action : std::uint8_t { lock, unlock };
  Face face = Face::front;
  Action action = Action::lock;
};

struct ControlInput {
  BodyId self = kNoBody;
  std::uint64_t step = 0;      // control steps since the world began
  double time_s = 0.0;
  const SensorReadings& sensors;
  const SimDef& def;
  std::mt19937_64& rng;        // this robot's own stream, seeded from the world's seed
};

struct ControlOutput {
  WheelSpeeds wheels;
  FaceMask beacons = 0;        // faces whose docking beacon is on
  std::vector<OutgoingMessage> messages;
  std::vector<LatchRequest> latches;
  std::string state;           // shown in snapshots and animations (e.g. "Flocking")
};

class RobotController {
 public:
  virtual ~RobotController() = default;
  virtual ControlOutput control(const ControlInput& in) = 0;
};

}  // namespace morphcheck::sim
