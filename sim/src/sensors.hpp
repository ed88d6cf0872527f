#pragma once
// The side IR sensors: proximity (distance to the nearest obstacle in each
// sensor's field) and docking-alignment beacon detection.
#include <vector>

#include "world_state.hpp"

namespace morphcheck::sim {

/// A face whose docking beacon is on.
struct BeaconEmitter {
  BodyId body = kNoBody;
  b2Vec2 point;    // face centre
  b2Vec2 normal;   // outward
};

std::vector<BeaconEmitter> active_beacons(const WorldState& w);

/// Fills readings.proximity for one robot.
void read_proximity(WorldState& w, BodyId robot, SensorReadings& readings);

/// Fills readings.beacon for one robot.
void read_beacons(WorldState& w, BodyId robot, const std::vector<BeaconEmitter>& emitters,
                  SensorReadings& readings);

}  // namespace morphcheck::sim
