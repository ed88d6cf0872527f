#pragma once
// One robot's sensor readings at one control step.
#include <array>
#include <vector>

#include "morphcheck/sim/faces.hpp"
#include "morphcheck/sim/ids.hpp"
#include "morphcheck/sim/ir_message.hpp"

namespace morphcheck::sim {

/// Sensors are numbered two per face, in face order: sensor 2f sits clockwise
/// of face f's docking unit, sensor 2f+1 counter-clockwise (on the front
/// face: 0 on the robot's right, 1 on its left).
inline constexpr int kSensorsPerFace = 2;
inline constexpr int kSideSensors = kFaceCount * kSensorsPerFace;

constexpr int sensor_index(Face f, int side) { return index(f) * kSensorsPerFace + side; }

/// What a lock on one face is doing.
enum class LatchState : std::uint8_t { open, closing, closed, opening };

struct FaceLink {
  LatchState latch = LatchState::open;
  BodyId partner = kNoBody;    // the body locked (or locking) to this face
  Face partner_face = Face::front;
};

struct SensorReadings {
  /// Distance to the nearest obstacle (robot, socket or wall) in each
  /// proximity sensor's field, in metres; the sensor range when none.
  std::array<double, kSideSensors> proximity{};
  /// Beacon intensity at each docking-alignment detector, 0 (none) .. 1 (at
  /// the emitter, head on).
  std::array<double, kSideSensors> beacon{};
  /// Messages heard since the last control step.
  std::vector<HeardMessage> messages;
  /// The docking units.
  std::array<FaceLink, kFaceCount> links{};
  /// Measured forward speed (m/s) and turn rate (rad/s), for stall detection.
  double speed_mps = 0.0;
  double turn_rate = 0.0;
};

}  // namespace morphcheck::sim
