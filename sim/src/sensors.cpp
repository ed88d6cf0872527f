// Cost matters here: every robot reads 16 sensors every control step. Each
// proximity read first asks Box2D's tree for the fixtures near the robot (one
// AABB query); a robot with nothing within range, the usual case in a sparse
// swarm, casts no ray at all, and the rays that are cast are tested against
// those few fixtures only. Beacons are few, so each robot tests each active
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

/// Collects the fixtures whose AABB overlaps a box, except the robot's own.
class NearbyFixtures final : public b2QueryCallback {
 public:
  NearbyFixtures(const b2Body* self, std::vector<b2Fixture*>& out) : self_(self), out_(out) {}
  bool ReportFixture(b2Fixture* fixture) override {
    if (fixture->GetBody() != self_) out_.push_back(fixture);
    return true;
  }

 private:
  const b2Body* self_;
  std::vector<b2Fixture*>& out_;
};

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
  const float reach = r.half_side * 1.4143f + range;  // corner sensors point outwards
  const b2Vec2 c = r.body->GetPosition();
  b2AABB box;
  box.lowerBound = c - b2Vec2(reach, reach);
  box.upperBound = c + b2Vec2(reach, reach);
  NearbyFixtures query(r.body, nearby);
  w.world.QueryAABB(&query, box);
  if (nearby.empty()) return;

  const float lateral = to_units(def.lateral_m);
  const float half_field = static_cast<float>(def.field_deg * 0.5 * 3.14159265358979323846 / 180.0);
  for (Face f : kFaces) {
    const float axis = r.body->GetAngle() + static_cast<float>(face_angle(f));
    for (int side = 0; side < kSensorsPerFace; ++side) {
      const b2Vec2 p = sensor_point(r, f, side, lateral);
      float best = 1.0f;
      for (int k = 0; k < kRaysPerProximitySensor; ++k) {
        const float a = axis + half_field * static_cast<float>(k - 1);
        best = std::min(best, nearest_hit(nearby, p, p + range * b2Vec2(std::cos(a), std::sin(a))));
      }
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
  const float reach = range + r.half_side * 1.4143f;
  const float cos_detector = cos_half_angle(def.field_deg);
  const float cos_emitter = cos_half_angle(w.def.beacon_emission_deg);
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
          in_sight = clear_line(w.world, e.point, c, e.body, robot);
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
