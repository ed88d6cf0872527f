// The IR communication channel. A message leaves one face's LED (a cone of
// ir_emission_deg), travels up to ir_comm.range_m in a straight line that
// robots, the socket and the walls block, and is heard by each receiving
// channel whose field holds the direction it comes from. The receiver learns
// only which channels heard it: that is its bearing estimate (paper s. 2).
// Faults are asked per delivery, so a loss hits one receiver, not all.
#include "ir_channel.hpp"

#include <cmath>

#include "body_geometry.hpp"
#include "line_of_sight.hpp"
#include "morphcheck/sim/pose.hpp"
#include "morphcheck/sim/units.hpp"

namespace morphcheck::sim {
namespace {

std::uint32_t send_key(const IrMessage& m) { return (static_cast<std::uint32_t>(m.kind) << 2) | static_cast<std::uint32_t>(index(m.face)); }

}  // namespace

FaceMask channels_for_bearing(double bearing, double field_deg) {
  const double half = field_deg * 0.5 * 3.14159265358979323846 / 180.0;
  FaceMask mask = 0;
  for (Face f : kFaces) {
    if (std::abs(wrap_angle(bearing - face_angle(f))) <= half) mask = static_cast<FaceMask>(mask | bit(f));
  }
  return mask;
}

double bearing_of_channels(FaceMask channels) {
  double x = 0.0;
  double y = 0.0;
  for (Face f : kFaces) {
    if (has(channels, f)) {
      x += std::cos(face_angle(f));
      y += std::sin(face_angle(f));
    }
  }
  return std::atan2(y, x);
}

void deliver_messages(WorldState& w) {
  // Held deliveries first, in the order they arrived.
  if (!w.held.empty()) {
    std::vector<std::pair<BodyId, HeardMessage>> still;
    for (auto& [id, heard] : w.held) {
      if (w.fault().hold(heard.message, id)) {
        still.emplace_back(id, heard);
      } else if (!w.bodies[id].dead) {
        w.bodies[id].inbox.push_back(heard);
      }
    }
    w.held.swap(still);
  }
  if (w.outbox.empty()) return;
  const float range = to_units(w.def.ir_comm.range_m);
  const float cos_emitter = w.cos_ir_emitter;
  thread_local std::vector<BodyId> candidates;
  for (const IrMessage& m : w.outbox) {
    BodyRecord& sender = w.bodies[m.sender];
    const std::uint64_t occurrence = sender.sends[send_key(m)]++;
    const b2Vec2 from = face_centre(sender, m.face);
    const b2Vec2 normal = face_normal(sender.body, m.face);
    candidates.clear();
    w.grid.for_each_near(from, range, [&](BodyId id) { candidates.push_back(id); });
    for (BodyId id : candidates) {
      BodyRecord& receiver = w.bodies[id];
      if (id == m.sender || receiver.socket || receiver.dead) continue;
      const b2Vec2 c = receiver.body->GetPosition();
      b2Vec2 dir = c - from;
      const float dist = dir.Normalize();
      if (dist > range || b2Dot(dir, normal) < cos_emitter) continue;
      if (!clear_line(w, from, c, m.sender, id)) continue;
      if (w.fault().drop(m, id, occurrence)) continue;
      const double bearing =
          wrap_angle(std::atan2(static_cast<double>(-dir.y), static_cast<double>(-dir.x)) -
                     static_cast<double>(receiver.body->GetAngle()));
      FaceMask channels = channels_for_bearing(bearing, w.def.ir_comm.field_deg);
      channels = static_cast<FaceMask>(channels | w.fault().crosstalk(m, id, channels));
      if (channels == 0) continue;
      const HeardMessage heard{m, channels, bearing_of_channels(channels)};
      if (w.fault().hold(m, id)) {
        w.held.emplace_back(id, heard);
      } else {
        receiver.inbox.push_back(heard);
      }
    }
  }
  w.outbox.clear();
}

}  // namespace morphcheck::sim
