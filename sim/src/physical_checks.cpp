#include "physical_checks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace morphcheck::sim {

namespace {

constexpr std::array<Face, 3> kSiteFaces{Face::back, Face::left, Face::right};

std::string name_of(const World& world, const std::vector<RobotView>& robots, BodyId b) {
  if (b == world.socket()) return "the socket";
  for (const RobotView& r : robots) {
    if (r.body == b) return r.name;
  }
  return fmt::format("body {}", b);
}

/// "robot 3" for an organism robot, whether named by its node ("3", the replay) or already so (simulate).
std::string robot_text(const std::string& name) { return name.rfind("robot ", 0) == 0 ? name : "robot " + name; }

PhysicalFinding finding(const char* property, std::vector<BodyId> bodies, std::string what) {
  std::sort(bodies.begin(), bodies.end());
  return {property, std::move(bodies), std::move(what)};
}

/// Two bodies docking at one face: two free bodies in its capture zone, or one there and one latched.
void capture_zones(const World& world, const std::vector<RobotView>& robots, std::vector<PhysicalFinding>& out) {
  // Only a body whose centre is within two sides of the recruiter's can be in a capture zone.
  const double reach = 2.0 * world.def().robot_side_m;
  for (const RobotView& rec : robots) {
    if (!rec.in_organism()) continue;
    const Pose rp = world.pose(rec.body);
    for (Face f : kSiteFaces) {
      std::vector<BodyId> at;
      for (const RobotView& r : robots) {
        if (r.in_organism() || world.dead(r.body) || world.link(r.body, Face::front).latch == LatchState::closed) continue;
        const Pose p = world.pose(r.body);
        if (std::hypot(p.x - rp.x, p.y - rp.y) > reach) continue;
        if (world.alignment(r.body, rec.body, f).within_capture) at.push_back(r.body);
      }
      const FaceLink& l = world.link(rec.body, f);
      if (l.latch != LatchState::open && !at.empty() && std::find(at.begin(), at.end(), l.partner) == at.end()) {
        at.push_back(l.partner);
      }
      if (at.size() < 2) continue;
      std::vector<std::string> names;
      for (BodyId b : at) names.push_back(name_of(world, robots, b));
      out.push_back(finding("no-double-docking", at,
                            fmt::format("two bodies at {}'s {} face: {}", robot_text(rec.name), face_name(f), fmt::join(names, " and "))));
    }
  }
}

/// Latches: every face a link names must name it back; no face named twice; no robot locked at two faces.
void latches(const World& world, const std::vector<RobotView>& robots, std::vector<PhysicalFinding>& out) {
  std::map<std::pair<BodyId, Face>, std::vector<BodyId>> named;
  for (BodyId b = 0; b < world.body_count(); ++b) {
    for (Face f : kFaces) {
      const FaceLink& l = world.link(b, f);
      if (l.latch != LatchState::open && l.partner != kNoBody) named[{l.partner, l.partner_face}].push_back(b);
    }
  }
  for (const auto& [face, by] : named) {
    if (by.size() < 2) continue;
    std::vector<std::string> names;
    for (BodyId b : by) names.push_back(name_of(world, robots, b));
    out.push_back(finding("no-double-docking", by,
                          fmt::format("{} latched at {}'s {} face", fmt::join(names, " and "),
                                      name_of(world, robots, face.first), face_name(face.second))));
  }
  std::vector<int> locked(world.body_count(), 0);
  for (const DockedPair& p : world.docked_pairs()) {
    if (++locked[p.newcomer] == 2) {
      out.push_back(finding("no-double-docking", {p.newcomer}, fmt::format("{} locked at two faces", name_of(world, robots, p.newcomer))));
    }
  }
}

}  // namespace

double overlap_tolerance_m(const SimDef& def) { return def.robot_side_m / 8.0; }

std::vector<PhysicalFinding> double_dockings(const World& world, const std::vector<RobotView>& robots) {
  std::vector<PhysicalFinding> out;
  capture_zones(world, robots, out);
  latches(world, robots, out);
  return out;
}

std::vector<PhysicalFinding> overlaps(const World& world, const std::vector<RobotView>& robots) {
  std::vector<PhysicalFinding> out;
  for (const BodyOverlap& o : world.overlaps(overlap_tolerance_m(world.def()))) {
    out.push_back(finding("no-overlap", {o.a, o.b},
                          fmt::format("{} and {} overlap by {:.1f} cm", name_of(world, robots, o.a),
                                      name_of(world, robots, o.b), 100.0 * o.depth_m)));
  }
  return out;
}

}  // namespace morphcheck::sim
