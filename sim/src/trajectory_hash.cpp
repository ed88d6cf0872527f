#include "trajectory_hash.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

#include "morphcheck/sim/pose.hpp"
#include "morphcheck/sim/units.hpp"

namespace morphcheck::sim {

void hash_step(WorldState& w) {
  thread_local std::vector<std::int32_t> words;
  words.clear();
  for (const BodyRecord& r : w.bodies) {
    const b2Vec2 p = r.body->GetPosition();
    words.push_back(static_cast<std::int32_t>(std::lround(to_metres(p.x) * 1e4)));
    words.push_back(static_cast<std::int32_t>(std::lround(to_metres(p.y) * 1e4)));
    words.push_back(static_cast<std::int32_t>(std::lround(wrap_angle(static_cast<double>(r.body->GetAngle())) * 1e4)));
    std::int32_t latches = 0;
    for (const FaceLink& l : r.links) latches = latches * 4 + static_cast<std::int32_t>(l.latch);
    words.push_back(latches);
  }
  XXH3_64bits_update(w.hash, words.data(), words.size() * sizeof(std::int32_t));
}

}  // namespace morphcheck::sim
