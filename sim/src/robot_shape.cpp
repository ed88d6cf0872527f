// Box2D keeps every polygon b2_polygonRadius (its "skin") away from others,
// and the contact solver lets skins overlap by b2_linearSlop before pushing
// back. Two boxes pressed together therefore rest with their polygons
// 2 * polygonRadius - linearSlop apart. Shrinking each polygon by half of
// that makes the resting outlines the true 8 cm boxes: pressed-together
// robots sit flush, and the decimetre scale (units.hpp) keeps what remains of
// the skin (the half-slop wobble) at a quarter of a millimetre.
#include "robot_shape.hpp"

namespace morphcheck::sim {

float skin_compensation() { return b2_polygonRadius - 0.5f * b2_linearSlop; }

void attach_box(b2Body* body, float side, float mass) {
  const float half = 0.5f * side - skin_compensation();
  b2PolygonShape box;
  box.SetAsBox(half, half);
  b2FixtureDef fixture;
  fixture.shape = &box;
  fixture.density = mass > 0.0f ? mass / (side * side) : 0.0f;
  fixture.friction = 0.3f;      // body against body: plastic on plastic
  fixture.restitution = 0.0f;   // robots do not bounce
  body->CreateFixture(&fixture);
  if (mass > 0.0f) {  // the true mass, not the slightly smaller polygon's
    b2MassData md;
    body->GetMassData(&md);
    const float scale = mass / md.mass;
    md.mass = mass;
    md.I *= scale;
    body->SetMassData(&md);
  }
}

}  // namespace morphcheck::sim
