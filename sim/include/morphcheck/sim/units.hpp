#pragma once
// The length scale between the robots' world (metres) and Box2D's.
//
// Box2D 2.4 is tuned for bodies of 0.1 to 10 units and keeps a polygon skin of
// b2_polygonRadius = 2 * b2_linearSlop = 0.01 units around every polygon.
// Debian's build fixes b2_lengthUnitsPerMeter at 1, so we scale ourselves:
// one Box2D unit is one decimetre. A robot (8 cm) is then 0.8 units, the
// arena (8 m) 80 units, and the skin 1 mm instead of 1 cm. The rest of the
// skin is compensated in robot_shape.cpp (see docs/simulation.md).
namespace morphcheck::sim {

inline constexpr float kUnitsPerMetre = 10.0f;

/// Metres -> Box2D units.
constexpr float to_units(double metres) { return static_cast<float>(metres) * kUnitsPerMetre; }
/// Box2D units -> metres.
constexpr double to_metres(float units) { return static_cast<double>(units) / kUnitsPerMetre; }

}  // namespace morphcheck::sim
