#pragma once
// The four side faces of a robot (or of the socket), in the order of the
// protocol's docking faces, and where each one points in the body's frame.
#include <array>
#include <cstdint>
#include <string_view>

namespace morphcheck::sim {

/// A side face. The robot drives towards its front (+x of the body frame);
/// left is +y, as on the grid of docs/shapes.md (left(h) is h turned 90 degrees ccw).
enum class Face : std::uint8_t { front = 0, left = 1, back = 2, right = 3 };

inline constexpr std::array<Face, 4> kFaces{Face::front, Face::left, Face::back, Face::right};
inline constexpr int kFaceCount = 4;

constexpr int index(Face f) { return static_cast<int>(f); }

/// Angle of the face's outward normal in the body frame, in radians.
constexpr double face_angle(Face f) { return index(f) * 1.5707963267948966; }

/// The face opposite f (front <-> back, left <-> right).
constexpr Face opposite(Face f) { return static_cast<Face>((index(f) + 2) % 4); }

std::string_view face_name(Face f);

/// A set of faces, bit i = face i.
using FaceMask = std::uint8_t;
constexpr FaceMask bit(Face f) { return static_cast<FaceMask>(1u << index(f)); }
constexpr bool has(FaceMask m, Face f) { return (m & bit(f)) != 0; }

}  // namespace morphcheck::sim
