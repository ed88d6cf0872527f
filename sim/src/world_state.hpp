#pragma once
// The world's insides, shared by the files that each do one part of a step
// (drive, sensors, IR channel, docking). Not a public header.
#include <box2d/box2d.h>
#include <xxhash.h>

#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "morphcheck/sim/controller.hpp"
#include "morphcheck/sim/fault_injector.hpp"
#include "morphcheck/sim/sensor_readings.hpp"
#include "morphcheck/sim/sim_def.hpp"
#include "spatial_grid.hpp"

namespace morphcheck::sim {

/// Per-body record. Box2D bodies carry BodyId + 1 in their user data; the
/// walls carry 0.
struct BodyRecord {
  b2Body* body = nullptr;
  bool socket = false;
  float half_side = 0.0f;              // units: the true half side (flush faces)
  std::unique_ptr<RobotController> controller;
  std::mt19937_64 rng;

  WheelSpeeds wheels;
  FaceMask beacons = 0;
  std::string state;
  bool dead = false;
  bool stalled = false;

  std::array<FaceLink, kFaceCount> links{};
  std::array<b2Joint*, kFaceCount> joints{};
  std::array<int, kFaceCount> latch_steps_left{};

  SensorReadings readings;             // last given to the controller
  std::vector<HeardMessage> inbox;     // heard during the last step
  std::unordered_map<std::uint32_t, std::uint64_t> sends;  // (kind, face) -> count
};

struct WorldState {
  SimDef def;
  std::uint64_t seed = 0;
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* ground = nullptr;
  std::vector<BodyRecord> bodies;
  BodyId socket = kNoBody;
  FaultInjector* faults = nullptr;
  FaultInjector no_faults;
  std::vector<IrMessage> outbox;       // sent, to be delivered at the next step
  /// Deliveries the fault injector holds in the channel (FaultInjector::hold).
  std::vector<std::pair<BodyId, HeardMessage>> held;
  std::uint64_t steps = 0;
  XXH3_state_t* hash = nullptr;
  SpatialGrid grid;                    // body centres, rebuilt at the start of each step
  std::vector<b2Vec2> centres;
  float max_body_radius = 0.0f;        // the largest bounding_radius of any body
  // Sensor geometry that follows from def, computed once (trigonometry is a
  // measurable part of a step when done per robot).
  float cos_beacon_detector = 0.0f;    // cos of half the beacon detectors' field
  float cos_beacon_emitter = 0.0f;     // cos of half the beacon LEDs' cone
  float cos_ir_emitter = 0.0f;         // cos of half the IR LED's cone
  b2Rot proximity_edge;                // half the proximity field, as a rotation

  FaultInjector& fault() { return faults != nullptr ? *faults : no_faults; }
};

/// The BodyId a fixture belongs to, kNoBody for a wall.
BodyId body_of(const b2Fixture* fixture);

/// Rebuilds w.grid from the bodies' current positions.
void index_bodies(WorldState& w);

/// A radius around a body's centre that holds all of it.
inline float bounding_radius(const BodyRecord& r) { return r.half_side * 1.4143f; }

}  // namespace morphcheck::sim
