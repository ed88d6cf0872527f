#pragma once
// A planar pose in metres and radians, the unit the simulation's callers use.
namespace morphcheck::sim {

struct Pose {
  double x = 0.0;        // metres, arena centre at 0
  double y = 0.0;        // metres, y points "north"
  double heading = 0.0;  // radians, direction of the front face, ccw from +x
};

/// The same angle in (-pi, pi].
double wrap_angle(double radians);

}  // namespace morphcheck::sim
