#pragma once
// A picture of the world at one moment, and the same as an SVG document.
#include <string>
#include <vector>

#include "morphcheck/sim/world.hpp"

namespace morphcheck::sim {

struct BodySnapshot {
  bool socket = false;
  Pose pose;
  double side_m = 0.0;
  std::string state;       // what the controller reports ("Socket" for the socket)
  FaceMask beacons = 0;
};

struct WorldSnapshot {
  double time_s = 0.0;
  double arena_side_m = 0.0;
  std::vector<BodySnapshot> bodies;   // indexed by BodyId
  std::vector<DockedPair> joints;
};

WorldSnapshot take_snapshot(const World& world);

/// A standalone SVG document: the arena, the socket, robots coloured by
/// state with a mark on their front face, lit beacons, docking joints.
std::string svg_snapshot(const WorldSnapshot& snapshot);

/// The colour a state is drawn in (the paper's states have fixed colours,
/// any other state a colour derived from its name).
std::string state_colour(const std::string& state);

}  // namespace morphcheck::sim
