#pragma once
// Where a body's faces and sensors are in world coordinates (Box2D units).
#include <box2d/box2d.h>

#include <cmath>

#include "morphcheck/sim/faces.hpp"
#include "world_state.hpp"

namespace morphcheck::sim {

/// The face's outward unit normal in world coordinates: the body's rotation
/// turned by a quarter turn per face (no trigonometry: sensors ask often).
inline b2Vec2 face_normal(const b2Body* body, Face face) {
  const b2Rot& q = body->GetTransform().q;
  switch (face) {
    case Face::front: return b2Vec2(q.c, q.s);
    case Face::left: return b2Vec2(-q.s, q.c);
    case Face::back: return b2Vec2(-q.c, -q.s);
    case Face::right: return b2Vec2(q.s, -q.c);
  }
  return b2Vec2(q.c, q.s);
}

/// The centre of the face, on the body's true (flush) outline.
inline b2Vec2 face_centre(const BodyRecord& r, Face face) {
  return r.body->GetPosition() + r.half_side * face_normal(r.body, face);
}

/// A sensor on a face: side 0 is clockwise of the docking unit, side 1
/// counter-clockwise, each `lateral` units from the face centre.
inline b2Vec2 sensor_point(const BodyRecord& r, Face face, int side, float lateral) {
  const b2Vec2 n = face_normal(r.body, face);
  const b2Vec2 tangent(-n.y, n.x);  // towards the face's counter-clockwise side
  return face_centre(r, face) + (side == 0 ? -lateral : lateral) * tangent;
}

/// cos of half a full opening angle in degrees.
inline float cos_half_angle(double full_deg) {
  return static_cast<float>(std::cos(full_deg * 0.5 * 3.14159265358979323846 / 180.0));
}

}  // namespace morphcheck::sim
