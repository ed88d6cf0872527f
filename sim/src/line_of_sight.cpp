#include "line_of_sight.hpp"

namespace morphcheck::sim {
namespace {

class Occluder final : public b2RayCastCallback {
 public:
  Occluder(BodyId a, BodyId b) : a_(a), b_(b) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float) override {
    const BodyId id = body_of(fixture);
    if (id != kNoBody && (id == a_ || id == b_)) return -1.0f;  // the two ends: look through
    blocked = true;
    return 0.0f;  // any other hit settles it: stop the cast
  }
  bool blocked = false;

 private:
  BodyId a_;
  BodyId b_;
};

}  // namespace

bool clear_line(const b2World& world, b2Vec2 p, b2Vec2 q, BodyId a, BodyId b) {
  if (b2DistanceSquared(p, q) < 1e-12f) return true;
  Occluder occluder(a, b);
  world.RayCast(&occluder, p, q);
  return !occluder.blocked;
}

}  // namespace morphcheck::sim
