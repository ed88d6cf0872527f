// Line of sight against the bodies near the segment, found in the spatial
// grid: each is first tested as its bounding circle, and only the few the
// segment passes close to get an exact polygon ray test. The arena is convex
// and has no inner walls, so walls never stand between two points inside it.
#include "line_of_sight.hpp"

#include <algorithm>

namespace morphcheck::sim {
namespace {

/// Squared distance from c to the segment p-q.
float distance_squared_to_segment(b2Vec2 c, b2Vec2 p, b2Vec2 q) {
  const b2Vec2 d = q - p;
  const float t = std::clamp(b2Dot(c - p, d) / b2Dot(d, d), 0.0f, 1.0f);
  return b2DistanceSquared(c, p + t * d);
}

}  // namespace

bool clear_line(const WorldState& w, b2Vec2 p, b2Vec2 q, BodyId a, BodyId b) {
  if (b2DistanceSquared(p, q) < 1e-12f) return true;
  const b2Vec2 mid = 0.5f * (p + q);
  const float half_length = 0.5f * (q - p).Length();
  bool blocked = false;
  b2RayCastInput ray;
  ray.p1 = p;
  ray.p2 = q;
  ray.maxFraction = 1.0f;
  w.grid.for_each_near(mid, half_length + w.max_body_radius, [&](BodyId id) {
    if (blocked || id == a || id == b) return;
    const BodyRecord& r = w.bodies[id];
    const float radius = bounding_radius(r);
    const float d2 = distance_squared_to_segment(r.body->GetPosition(), p, q);
    if (d2 > radius * radius) return;
    if (d2 < r.half_side * r.half_side * 0.98f) {  // through the inscribed circle: certainly blocked
      blocked = true;
      return;
    }
    b2RayCastOutput out;
    for (const b2Fixture* f = r.body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      if (f->RayCast(&out, ray, 0)) blocked = true;
    }
  });
  return !blocked;
}

}  // namespace morphcheck::sim
