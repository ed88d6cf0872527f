#pragma once
// Motion skills: the behaviours of the paper's section 3.2 reduced to what
// the wheels do, for a protocol controller to pick from state by state. Each
// reads only the robot's own sensor readings (no world knowledge), so the
// same skill would run on a real robot.
#include <cstdint>
#include <random>

#include "morphcheck/sim/controller.hpp"
#include "morphcheck/sim/sensor_readings.hpp"
#include "morphcheck/sim/sim_def.hpp"

namespace morphcheck::sim {

/// Forward speed (m/s) and turn rate (rad/s, + counter-clockwise) as wheel speeds.
WheelSpeeds differential(double speed_mps, double turn_rate, const SimDef& def);

/// The nearest proximity reading of the sensors that look ahead (both front
/// sensors and the front-most sensor of each side face), in metres.
double nearest_ahead(const SensorReadings& s);

/// Flocking: wander straight at the wandering speed with occasional random
/// turns; spin away from anything the proximity sensors see ahead.
class RandomWalk {
 public:
  WheelSpeeds step(const SensorReadings& s, const SimDef& def, std::mt19937_64& rng);

 private:
  int turn_steps_left_ = 0;
  double turn_rate_ = 0.0;
  bool avoiding_ = false;
};

/// LocateBeacon: turn towards a bearing (radians, robot frame) and drive at
/// `speed` once roughly facing it.
WheelSpeeds head_for_bearing(double bearing, double speed_mps, const SimDef& def);

/// Alignment: turn to balance the two front beacon detectors (the beacon is
/// then straight ahead), approach at the aligning speed, and in the last few
/// centimetres, where the beacon LEDs no longer reach the detectors, close in
/// on proximity, balancing the two front proximity sensors (square to the face).
struct AlignCommand {
  WheelSpeeds wheels;
  bool beacon_seen = false;   // on any detector
  bool in_position = false;   // square to the face and within dock distance: send DockingReady
  double imbalance = 0.0;     // (left - right) / (left + right) of the front detectors
  double front_distance_m = 0.0;
};
AlignCommand align_to_beacon(const SensorReadings& s, const SimDef& def);

/// Docking: creep straight in, square to the face, until flush; then hold.
WheelSpeeds docking_approach(const SensorReadings& s, const SimDef& def);

/// Stall detection: the wheels are asked to move and the body does not.
class StallDetector {
 public:
  /// True once the robot has been stuck for `patience` consecutive steps.
  bool update(const WheelSpeeds& commanded, const SensorReadings& s, int patience = 30);

 private:
  int stuck_steps_ = 0;
};

/// Disassembly: back straight away from the face the robot was docked to,
/// so its front still faces that robot when it says it has left; done()
/// when it has gone `distance_m`.
class BackOff {
 public:
  void start(const SimDef& def, double distance_m = 0.06);
  WheelSpeeds step(const SimDef& def);
  bool done() const { return steps_left_ == 0; }

 private:
  int steps_left_ = 0;
};

/// Recover: back off, then turn by a random angle; done() when finished.
class Recover {
 public:
  void start(const SimDef& def, std::mt19937_64& rng);
  WheelSpeeds step(const SimDef& def);
  bool done() const { return back_steps_left_ == 0 && turn_steps_left_ == 0; }

 private:
  int back_steps_left_ = 0;
  int turn_steps_left_ = 0;
  double turn_rate_ = 0.0;
};

}  // namespace morphcheck::sim
