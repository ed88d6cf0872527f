// Cost matters here: every robot reads 16 sensors every control step. Each
// proximity read first collects the bodies near the robot from the spatial
// grid (and the walls, when the robot is near one); a robot with nothing
// within range, the usual case in a sparse swarm, casts no ray at all, and
// the rays that are cast are tested against those few fixtures only, never
// through Box2D's tree. Beacons are few, so each robot tests each active
// beacon by distance before any geometry.
#include "sensors.hpp"

#include <algorithm>
#include <cmath>

#include "body_geometry.hpp"
#include "line_of_sight.hpp"
#include "morphcheck/sim/noise.hpp"
#include "morphcheck/sim/units.hpp"

namespace morphcheck::sim {
namespace {

// Rays across each proximity field: its two edges and its axis.
constexpr int kRaysPerProximitySensor = 3;

float nearest_hit(const std::vector<b2Fixture*>& fixtures, b2Vec2 from, b2Vec2 to) {
  b2RayCastInput in;
  in.p1 = from;
  in.p2 = to;
  in.maxFraction = 1.0f;
  float best = 1.0f;
  for (b2Fixture* f : fixtures) {
    b2RayCastOutput out;
    if (f->RayCast(&out, in, 0) && out.fraction < best) best = out.fraction;
  }
  return best;
}

/// The nearby fixtures that can be in front of one face: a body entirely
/// behind the face's plane cannot be seen by its sensors.
void in_front_of(const std::vector<b2Fixture*>& nearby, b2Vec2 face_point, b2Vec2 normal,
                 std::vector<b2Fixture*>& out) {
  out.clear();
  for (b2Fixture* f : nearby) {
    const b2Body* b = f->GetBody();
    const BodyId id = body_of(f);
    // Walls are long: test them by their AABB's extent along the normal.
    const b2AABB& box = f->GetAABB(0);
    const b2Vec2 half = 0.5f * (box.upperBound - box.lowerBound);
    const float extent = id == kNoBody ? std::abs(half.x * normal.x) + std::abs(half.y * normal.y)
                                       : half.Length();
    const b2Vec2 centre = id == kNoBody ? box.GetCenter() : b->GetPosition();
    if (b2Dot(centre - face_point, normal) > -extent) out.push_back(f);
  }
}

}  // namespace

std::vector<BeaconEmitter> active_beacons(const WorldState& w) {
  std::vector<BeaconEmitter> emitters;
  for (BodyId id = 0; id < w.bodies.size(); ++id) {
    const BodyRecord& r = w.bodies[id];
    if (r.beacons == 0 || r.dead) continue;
    for (Face f : kFaces) {
      if (has(r.beacons, f)) emitters.push_back({id, face_centre(r, f), face_normal(r.body, f)});
    }
  }
  return emitters;
}

void read_proximity(WorldState& w, BodyId robot, SensorReadings& readings) {
  const SensorDef& def = w.def.proximity;
  BodyRecord& r = w.bodies[robot];
  readings.proximity.fill(def.range_m);

  thread_local std::vector<b2Fixture*> nearby;
  nearby.clear();
  const float range = to_units(def.range_m);
  const float reach = bounding_radius(r) + range;  // corner sensors point outwards
  const b2Vec2 c = r.body->GetPosition();
  w.grid.for_each_near(c, reach + w.max_body_radius, [&](BodyId id) {
    if (id == robot) return;
    const BodyRecord& o = w.bodies[id];
    const float d = reach + bounding_radius(o);
    if (b2DistanceSquared(o.body->GetPosition(), c) > d * d) return;
    for (b2Fixture* f = o.body->GetFixtureList(); f != nullptr; f = f->GetNext()) nearby.push_back(f);
  });
  const float inner = to_units(w.def.arena_side_m) * 0.5f - reach;
  if (std::abs(c.x) > inner || std::abs(c.y) > inner) {
    for (b2Fixture* f = w.ground->GetFixtureList(); f != nullptr; f = f->GetNext()) nearby.push_back(f);
  }
  if (nearby.empty()) return;

  const float lateral = to_units(def.lateral_m);
  // The field's edge rays: the face normal turned by +- half the field.
  const b2Rot& edge = w.proximity_edge;
  thread_local std::vector<b2Fixture*> facing;
  for (Face f : kFaces) {
    const b2Vec2 axis = face_normal(r.body, f);
    in_front_of(nearby, face_centre(r, f), axis, facing);
    if (facing.empty()) continue;
    const b2Vec2 rays[kRaysPerProximitySensor] = {b2MulT(edge, axis), axis, b2Mul(edge, axis)};
    for (int side = 0; side < kSensorsPerFace; ++side) {
      const b2Vec2 p = sensor_point(r, f, side, lateral);
      float best = 1.0f;
      for (const b2Vec2& ray : rays) best = std::min(best, nearest_hit(facing, p, p + range * ray));
      if (best >= 1.0f) continue;  // nothing seen: the reading stays at range, without noise
      const double d = static_cast<double>(best) * def.range_m + def.noise_sd * standard_normal(r.rng);
      readings.proximity[static_cast<std::size_t>(sensor_index(f, side))] = std::clamp(d, 0.0, def.range_m);
    }
  }
}

void read_beacons(WorldState& w, BodyId robot, const std::vector<BeaconEmitter>& emitters,
                  SensorReadings& readings) {
  readings.beacon.fill(0.0);
  if (emitters.empty()) return;
  const SensorDef& def = w.def.beacon;
  BodyRecord& r = w.bodies[robot];
  const float range = to_units(def.range_m);
  const float reach = range + bounding_radius(r);
  const float cos_detector = w.cos_beacon_detector;
  const float cos_emitter = w.cos_beacon_emitter;
  const float lateral = to_units(def.lateral_m);
  const b2Vec2 c = r.body->GetPosition();
  for (const BeaconEmitter& e : emitters) {
    if (e.body == robot || b2DistanceSquared(e.point, c) > reach * reach) continue;
    bool sight_checked = false;
    bool in_sight = false;
    for (Face f : kFaces) {
      const b2Vec2 axis = face_normal(r.body, f);
      for (int side = 0; side < kSensorsPerFace; ++side) {
        const b2Vec2 p = sensor_point(r, f, side, lateral);
        b2Vec2 to_emitter = e.point - p;
        const float dist = to_emitter.Normalize();
        if (dist > range) continue;
        const float cos_d = b2Dot(axis, to_emitter);    // at the detector
        const float cos_e = -b2Dot(e.normal, to_emitter);  // at the emitter
        // A detector exactly at the emitter (docked face to face) sees it head on.
        const bool touching = dist < 1e-4f;
        if (!touching && (cos_d < cos_detector || cos_e < cos_emitter)) continue;
        if (!sight_checked) {  // one line of sight per emitter and robot
          in_sight = clear_line(w, e.point, c, e.body, robot);
          sight_checked = true;
        }
        if (!in_sight) break;
        const double intensity =
            touching ? 1.0 : (1.0 - dist / range) * static_cast<double>(std::max(cos_d, 0.0f)) * cos_e;
        const double noisy = std::clamp(intensity + def.noise_sd * standard_normal(r.rng), 0.0, 1.0);
        double& reading = readings.beacon[static_cast<std::size_t>(sensor_index(f, side))];
        reading = std::max(reading, noisy);
      }
      if (sight_checked && !in_sight) break;
    }
  }
}

}  // namespace morphcheck::sim
