// Where the replay's bodies stand: the organism's grid laid into the arena
// (docs/shapes.md, "The grid and the open-site rule": the seed at (0, 0) facing north, the socket north of
// it), and the free robots' starting places in front of the sites they go for.
#include <algorithm>
#include <cmath>

#include "replay_internal.hpp"

namespace morphcheck::sim::replay_detail {

namespace {
// In front of the face, well inside the beacon's 25 cm: the robot hears
// MSG-Recruitment, sees the beacon and aligns within seconds, so the
// recruiter's timer T (15 s) does not run out on the way.
constexpr double kStartDistanceM = 0.16;
// Competitors for one site stand beside the first, inside the beacon's cone.
constexpr double kCompetitorSpacingM = 0.13;
constexpr double kClearanceM = 0.12;   // from every cell the organism will fill, and from other robots
constexpr double kStepOutM = 0.05;
}  // namespace

SceneGeometry::SceneGeometry(const organisms::Tree& tree, double cell_m)
    : tree_(tree), layout_(tree, organisms::GridOptions{true}), cell_m_(cell_m) {}

Pose SceneGeometry::cell_pose(organisms::Cell c, organisms::Heading h) const {
  // The socket's cell (0, 1) is the arena's origin.
  return {c.x * cell_m_, (c.y - organisms::kSocketCell.y) * cell_m_, std::atan2(h.y, h.x)};
}

Pose SceneGeometry::node_pose(organisms::NodeId node) const {
  const organisms::Placement& p = layout_.placement(node);
  return cell_pose(p.cell, p.heading);
}

Pose SceneGeometry::face_pose(organisms::NodeId recruiter, organisms::Side side) const {
  const Pose r = node_pose(recruiter);
  const double normal = wrap_angle(r.heading + face_angle(face_of(side)));
  return {r.x + 0.5 * cell_m_ * std::cos(normal), r.y + 0.5 * cell_m_ * std::sin(normal), normal};
}

Pose SceneGeometry::docking_cell(organisms::NodeId recruiter, organisms::Side side) const {
  const organisms::SiteGeometry s = organisms::site_geometry(layout_.placement(recruiter), side);
  return cell_pose(s.cell, organisms::kNorth);
}

Pose SceneGeometry::approach_cell(organisms::NodeId recruiter, organisms::Side side) const {
  const organisms::SiteGeometry s = organisms::site_geometry(layout_.placement(recruiter), side);
  return cell_pose(s.approach, organisms::kNorth);
}

std::string SceneGeometry::approach_blocker(organisms::NodeId recruiter, organisms::Side side,
                                            const std::vector<std::string>& docked) const {
  const organisms::SiteGeometry s = organisms::site_geometry(layout_.placement(recruiter), side);
  if (s.approach == organisms::kSocketCell) return "the socket";
  for (organisms::NodeId n = 0; n < layout_.placements().size(); ++n) {
    const std::string name = tree_.display_name(n);
    if (std::find(docked.begin(), docked.end(), name) == docked.end()) continue;
    if (layout_.placement(n).cell == s.approach) return "robot " + name;
  }
  return "";
}

Pose free_robot_start(const SceneGeometry& g, organisms::NodeId recruiter, organisms::Side side, int k,
                      const std::vector<Pose>& placed, const ReplayPlacement& placement) {
  const Pose face = g.face_pose(recruiter, side);
  const double nx = std::cos(face.heading), ny = std::sin(face.heading);
  // k = 0 straight out, then alternately to either side.
  const double first_side = placement.mirrored ? -1.0 : 1.0;
  const double lateral = k == 0 ? 0.0 : kCompetitorSpacingM * ((k + 1) / 2) * (k % 2 == 1 ? first_side : -first_side);
  auto clear = [&](double x, double y) {
    if (std::hypot(x, y) < kClearanceM) return false;  // the socket
    for (const organisms::Placement& p : g.layout().placements()) {
      const Pose c = g.cell_pose(p.cell, p.heading);
      if (std::hypot(x - c.x, y - c.y) < kClearanceM) return false;
    }
    for (const Pose& q : placed) {
      if (std::hypot(x - q.x, y - q.y) < kClearanceM) return false;
    }
    return true;
  };
  double d = kStartDistanceM * placement.distance_factor;
  double x = 0.0, y = 0.0;
  for (int attempt = 0; attempt < 40; ++attempt, d += kStepOutM) {
    x = face.x + d * nx - lateral * ny;
    y = face.y + d * ny + lateral * nx;
    if (clear(x, y)) break;
  }
  // Turned towards the face's centre.
  return {x, y, std::atan2(face.y - y, face.x - x)};
}

}  // namespace morphcheck::sim::replay_detail
