// A closed lock is a rigid b2WeldJoint at the exact docked pose: the
// newcomer's front face flush against the recruiter's face, centres one robot
// side apart, headings opposite across the joint. The newcomer is moved onto
// that pose first (the docking unit's guides absorb the small misalignment
// the tolerances allow), so an organism's robots sit exactly on the grid.
// Welded bodies do not collide with each other (collideConnected = false),
// so docked neighbours never push each other apart.
#include "docking.hpp"

#include <cmath>

#include "body_geometry.hpp"
#include "morphcheck/sim/pose.hpp"
#include "morphcheck/sim/units.hpp"

namespace morphcheck::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Where the newcomer's centre and heading are when docked at body's face.
b2Transform docked_transform(const WorldState& w, BodyId newcomer, BodyId body, Face face) {
  const BodyRecord& a = w.bodies[body];
  const BodyRecord& n = w.bodies[newcomer];
  const b2Vec2 normal = face_normal(a.body, face);
  const b2Vec2 centre = a.body->GetPosition() + (a.half_side + n.half_side) * normal;
  const double heading = wrap_angle(static_cast<double>(a.body->GetAngle()) + face_angle(face) + kPi);
  return b2Transform(centre, b2Rot(static_cast<float>(heading)));
}

bool face_free(const BodyRecord& r, Face f) { return r.links[index(f)].latch == LatchState::open; }

void set_link(BodyRecord& r, Face f, LatchState s, BodyId partner, Face partner_face) {
  r.links[index(f)] = FaceLink{s, partner, partner_face};
}

/// Bodies whose centre is within `reach` of p (the grid is current: locks
/// are requested during the control phase, after it was rebuilt).
std::vector<BodyId> bodies_near(const WorldState& w, b2Vec2 p, float reach) {
  std::vector<BodyId> out;
  w.grid.for_each_near(p, reach, [&](BodyId id) {
    if (b2DistanceSquared(w.bodies[id].body->GetPosition(), p) <= reach * reach) out.push_back(id);
  });
  return out;
}

void start_closing(WorldState& w, BodyId body, Face face, BodyId newcomer) {
  set_link(w.bodies[body], face, LatchState::closing, newcomer, Face::front);
  set_link(w.bodies[newcomer], Face::front, LatchState::closing, body, face);
  w.bodies[body].latch_steps_left[index(face)] = w.def.docking_steps;
}

}  // namespace

Alignment measure_alignment(const WorldState& w, BodyId newcomer, BodyId body, Face face) {
  const BodyRecord& a = w.bodies[body];
  const BodyRecord& n = w.bodies[newcomer];
  const b2Vec2 normal = face_normal(a.body, face);
  const b2Vec2 tangent(-normal.y, normal.x);
  const b2Vec2 offset = face_centre(n, Face::front) - face_centre(a, face);
  Alignment al;
  al.lateral_m = to_metres(b2Dot(offset, tangent));
  al.gap_m = to_metres(b2Dot(offset, normal));
  const double want = static_cast<double>(a.body->GetAngle()) + face_angle(face) + kPi;
  al.angle = wrap_angle(static_cast<double>(n.body->GetAngle()) - want);
  const SimDef& d = w.def;
  const double angle_tolerance = d.dock_angle_tolerance_deg * kPi / 180.0;
  const bool facing = al.gap_m >= -0.005;  // not already past the face
  al.within_tolerance = facing && std::abs(al.lateral_m) <= d.dock_lateral_tolerance_m &&
                        al.gap_m <= d.dock_gap_tolerance_m && std::abs(al.angle) <= angle_tolerance;
  al.within_capture = facing && std::abs(al.lateral_m) <= 2 * d.dock_lateral_tolerance_m &&
                      al.gap_m <= d.dock_capture_gap_m && std::abs(al.angle) <= 2 * angle_tolerance;
  return al;
}

void request_latch(WorldState& w, BodyId body, const LatchRequest& request) {
  BodyRecord& r = w.bodies[body];
  const Face face = request.face;
  FaceLink& link = r.links[index(face)];
  if (request.action == LatchRequest::Action::unlock) {
    if (link.latch == LatchState::closed) {
      link.latch = LatchState::opening;
      w.bodies[link.partner].links[index(link.partner_face)].latch = LatchState::opening;
      r.latch_steps_left[index(face)] = w.def.undocking_steps;
    }
    return;
  }
  if (link.latch != LatchState::open) return;
  const float reach = 2.5f * 2.0f * w.max_body_radius;  // a capture-zone partner is well within
  for (BodyId other : bodies_near(w, r.body->GetPosition(), reach)) {
    if (other == body) continue;
    BodyRecord& o = w.bodies[other];
    if (face == Face::front) {  // this robot docks onto a face of `other`
      for (Face g : kFaces) {
        if (face_free(o, g) && measure_alignment(w, body, other, g).within_capture) {
          start_closing(w, other, g, body);
          return;
        }
      }
    } else if (!o.socket && face_free(o, Face::front) &&
               measure_alignment(w, other, body, face).within_capture) {
      start_closing(w, body, face, other);
      return;
    }
  }
}

void advance_latches(WorldState& w) {
  for (BodyId id = 0; id < w.bodies.size(); ++id) {
    BodyRecord& r = w.bodies[id];
    for (Face f : kFaces) {
      FaceLink& link = r.links[index(f)];
      // The timer runs on the face that asked: the recruiter's face for a
      // closing lock, either side for an opening one.
      int& left = r.latch_steps_left[index(f)];
      if (left <= 0 || (link.latch != LatchState::closing && link.latch != LatchState::opening)) continue;
      if (--left > 0) continue;
      const BodyId partner = link.partner;
      if (link.latch == LatchState::opening) {
        unweld_now(w, id, f);
        continue;
      }
      // Closing: the recruiter's face (f) against the newcomer's front.
      const bool fails = w.fault().lock_fails(id, f, partner) ||
                         !measure_alignment(w, partner, id, f).within_tolerance;
      set_link(r, f, LatchState::open, kNoBody, Face::front);
      set_link(w.bodies[partner], Face::front, LatchState::open, kNoBody, Face::front);
      if (!fails) weld_now(w, id, f, partner);
    }
  }
}

bool weld_now(WorldState& w, BodyId body, Face face, BodyId newcomer) {
  BodyRecord& a = w.bodies[body];
  BodyRecord& n = w.bodies[newcomer];
  if (body == newcomer || n.socket || !face_free(a, face) || !face_free(n, Face::front)) return false;
  const b2Transform t = docked_transform(w, newcomer, body, face);
  n.body->SetTransform(t.p, t.q.GetAngle());
  n.body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  n.body->SetAngularVelocity(0.0f);

  b2WeldJointDef def;
  def.bodyA = a.body;
  def.bodyB = n.body;
  def.localAnchorA = a.body->GetLocalPoint(face_centre(a, face));
  def.localAnchorB = n.body->GetLocalPoint(face_centre(n, Face::front));
  def.referenceAngle = n.body->GetAngle() - a.body->GetAngle();
  def.collideConnected = false;
  def.stiffness = 0.0f;  // rigid
  b2Joint* joint = w.world.CreateJoint(&def);
  a.joints[index(face)] = joint;
  set_link(a, face, LatchState::closed, newcomer, Face::front);
  set_link(n, Face::front, LatchState::closed, body, face);
  return true;
}

void unweld_now(WorldState& w, BodyId body, Face face) {
  BodyRecord& a = w.bodies[body];
  FaceLink& link = a.links[index(face)];
  if (link.partner == kNoBody) return;
  BodyRecord& n = w.bodies[link.partner];
  // The joint is kept by the face that was docked onto; either side may ask.
  b2Joint*& mine = a.joints[index(face)];
  b2Joint*& theirs = n.joints[index(link.partner_face)];
  if (mine != nullptr) w.world.DestroyJoint(mine);
  if (theirs != nullptr) w.world.DestroyJoint(theirs);
  mine = nullptr;
  theirs = nullptr;
  set_link(n, link.partner_face, LatchState::open, kNoBody, Face::front);
  a.latch_steps_left[index(face)] = 0;
  n.latch_steps_left[index(link.partner_face)] = 0;
  set_link(a, face, LatchState::open, kNoBody, Face::front);
}

}  // namespace morphcheck::sim
