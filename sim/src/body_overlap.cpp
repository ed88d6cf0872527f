// How deep two bodies' true outlines interpenetrate. Box2D keeps bodies
// apart only softly: its solver lets the rounded polygons (robot_shape.cpp)
// overlap by b2_linearSlop at rest, which leaves the true 8 cm outlines
// flush, and pushes back harder the deeper they go. A crowd pushing on one
// body can still press it into another; that is what this measures.
#include <box2d/box2d.h>

#include <algorithm>

#include "morphcheck/sim/units.hpp"
#include "morphcheck/sim/world.hpp"
#include "world_state.hpp"

namespace morphcheck::sim {

namespace {

/// The depth (metres) by which the true outlines of two bodies overlap; 0 when they do not.
double true_outline_depth(const BodyRecord& a, const BodyRecord& b) {
  const b2Fixture* fa = a.body->GetFixtureList();
  const b2Fixture* fb = b.body->GetFixtureList();
  if (fa == nullptr || fb == nullptr) return 0.0;
  const auto* pa = static_cast<const b2PolygonShape*>(fa->GetShape());
  const auto* pb = static_cast<const b2PolygonShape*>(fb->GetShape());
  b2Manifold manifold;
  b2CollidePolygons(&manifold, pa, a.body->GetTransform(), pb, b.body->GetTransform());
  if (manifold.pointCount == 0) return 0.0;
  b2WorldManifold world;
  world.Initialize(&manifold, a.body->GetTransform(), pa->m_radius, b.body->GetTransform(), pb->m_radius);
  float deepest = 0.0f;
  for (int i = 0; i < manifold.pointCount; ++i) deepest = std::min(deepest, world.separations[i]);
  // The separation is between the rounded polygons, each b2_linearSlop / 2
  // proud of the true outline (robot_shape.cpp): the outlines meet at -slop.
  return std::max(0.0, -to_metres(deepest + b2_linearSlop));
}

}  // namespace

std::vector<BodyOverlap> World::overlaps(double min_depth_m) const {
  const WorldState& w = *state_;
  std::vector<BodyOverlap> out;
  for (BodyId i = 0; i < w.bodies.size(); ++i) {
    const BodyRecord& a = w.bodies[i];
    for (BodyId j = i + 1; j < w.bodies.size(); ++j) {
      const BodyRecord& b = w.bodies[j];
      const float reach = bounding_radius(a) + bounding_radius(b);
      if (b2DistanceSquared(a.body->GetPosition(), b.body->GetPosition()) >= reach * reach) continue;
      const double depth = true_outline_depth(a, b);
      if (depth > min_depth_m) out.push_back({i, j, depth});
    }
  }
  return out;
}

void World::place(BodyId body, const Pose& pose) {
  b2Body* b = state_->bodies.at(body).body;
  b->SetTransform(b2Vec2(to_units(pose.x), to_units(pose.y)), static_cast<float>(pose.heading));
  b->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  b->SetAngularVelocity(0.0f);
}

}  // namespace morphcheck::sim
