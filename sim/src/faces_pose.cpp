// The small helpers of faces.hpp and pose.hpp.
#include <cmath>

#include "morphcheck/sim/faces.hpp"
#include "morphcheck/sim/pose.hpp"

namespace morphcheck::sim {

std::string_view face_name(Face f) {
  switch (f) {
    case Face::front: return "front";
    case Face::left: return "left";
    case Face::back: return "back";
    case Face::right: return "right";
  }
  return "?";
}

double wrap_angle(double radians) {
  constexpr double kTwoPi = 6.283185307179586;
  double a = std::fmod(radians, kTwoPi);
  if (a <= -kTwoPi / 2) a += kTwoPi;
  if (a > kTwoPi / 2) a -= kTwoPi;
  return a;
}

}  // namespace morphcheck::sim
