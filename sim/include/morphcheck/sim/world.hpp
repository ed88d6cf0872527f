#pragma once
// The physical world: a walled arena seen from above, square robots driven
// by two wheels, a socket box, IR sensors, the IR channel and the docking
// units, stepped at a fixed control period. It knows nothing of the
// protocol: controllers (controller.hpp) decide everything a robot does.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "morphcheck/sim/controller.hpp"
#include "morphcheck/sim/faces.hpp"
#include "morphcheck/sim/fault_injector.hpp"
#include "morphcheck/sim/ids.hpp"
#include "morphcheck/sim/pose.hpp"
#include "morphcheck/sim/sensor_readings.hpp"
#include "morphcheck/sim/sim_def.hpp"

namespace morphcheck::sim {

struct WorldState;  // Box2D and the per-body records (src/world_state.hpp)

/// How far a newcomer's front is from docking at a face of another body.
struct Alignment {
  double lateral_m = 0.0;      // along the face, + towards the face's left
  double gap_m = 0.0;          // between the two faces, + when apart
  double angle = 0.0;          // radians, heading error against face to face
  bool within_tolerance = false;  // a lock closing now would hold it
  bool within_capture = false;    // close enough for a lock to start closing on it
};

/// Two bodies (robots, the socket) whose true outlines interpenetrate.
struct BodyOverlap {
  BodyId a = kNoBody;          // a < b
  BodyId b = kNoBody;
  double depth_m = 0.0;        // how far the outlines overlap, along the contact normal
};

/// Two bodies joined by a closed lock.
struct DockedPair {
  BodyId body = kNoBody;       // the recruiter (or the socket)
  Face face = Face::back;
  BodyId newcomer = kNoBody;   // docked with its front face
};

class World {
 public:
  World(const SimDef& def, std::uint64_t seed);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // --- building the scene. Bodies are numbered in the order they are added.
  BodyId add_robot(const Pose& pose, std::unique_ptr<RobotController> controller = nullptr);
  void set_controller(BodyId robot, std::unique_ptr<RobotController> controller);
  /// The power socket: a static box whose faces can emit a docking beacon.
  BodyId add_socket(const Pose& pose);
  void set_socket_beacons(FaceMask faces);
  /// Not owned; nullptr for none.
  void set_fault_injector(FaultInjector* faults);

  // --- running
  /// One control period: IR delivery (of what was sent since the last
  /// step), sensing, control, physics, locks.
  void step();
  void run_for(double seconds);

  // --- looking
  const SimDef& def() const;
  double time_s() const;
  std::uint64_t steps() const;
  std::size_t body_count() const;
  bool is_socket(BodyId body) const;
  BodyId socket() const;  // kNoBody when there is none
  Pose pose(BodyId body) const;
  const std::string& state(BodyId body) const;
  FaceMask beacons(BodyId body) const;
  bool dead(BodyId body) const;
  const FaceLink& link(BodyId body, Face face) const;
  std::vector<DockedPair> docked_pairs() const;
  /// The readings the controller got at the last step.
  const SensorReadings& last_readings(BodyId robot) const;
  /// Fresh readings now (no messages), for tests and tools.
  SensorReadings sense(BodyId robot);
  /// XXH3 of every body's quantised pose and lock states after each step.
  std::uint64_t trajectory_hash() const;
  Alignment alignment(BodyId newcomer, BodyId body, Face face) const;
  /// Every pair of bodies (robots and the socket, not the walls) whose true
  /// outlines overlap by more than min_depth_m, in body order (body_overlap.cpp).
  std::vector<BodyOverlap> overlaps(double min_depth_m) const;

  // --- acting directly (scenario set-up, tests, robots without a controller)
  void set_wheels(BodyId robot, WheelSpeeds wheels);
  void set_beacons(BodyId robot, FaceMask faces);
  /// Queues a message; robots hear it in the readings of the next step.
  void send(BodyId sender, MessageKind kind, FaceMask faces, BodyId to = kNoBody);
  /// Locks newcomer's front to body's face at once, moving the newcomer to
  /// the exact docked pose. False if either face is already in use.
  bool weld(BodyId body, Face face, BodyId newcomer);
  /// Opens the lock on this face at once.
  void unweld(BodyId body, Face face);
  /// Moves a body to a pose at once, at rest (scene set-up and tests: a
  /// placement physics would not make).
  void place(BodyId body, const Pose& pose);

 private:
  std::unique_ptr<WorldState> state_;
};

}  // namespace morphcheck::sim
