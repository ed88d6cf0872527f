// The property monitors of the replay (model.md §4 on the concrete run).
// Each looks at bodies, welds, latches, beacons and the messages heard,
// never at the trace: a replay reproduces a safety violation only when the
// physical state shows it. Deadlock and livelock are the engine's (they
// need the protocol's progress and the trace's cycle).
#include <cmath>
#include <deque>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "replay_internal.hpp"

namespace morphcheck::sim::replay_detail {

namespace {
// A welded robot this far from its node's cell centre, or turned this far
// from its heading, is not at its node (a weld holds a robot within the
// docking tolerance, a few millimetres and degrees).
constexpr double kOffCellM = 0.03;
constexpr double kOffHeadingRad = 0.35;
// A recruiter hears its lock close at its next control step and switches the
// beacon off in the step it handles that: a beacon lit on a filled face for
// this long (two periods) is one the recruiter left on.
constexpr int kBeaconGraceSteps = 2;
constexpr std::array<Face, 3> kSiteFaces{Face::back, Face::left, Face::right};

std::optional<organisms::Side> side_of(Face f) {
  switch (f) {
    case Face::back: return organisms::Side::Back;
    case Face::left: return organisms::Side::Left;
    case Face::right: return organisms::Side::Right;
    default: return std::nullopt;
  }
}
}  // namespace

std::optional<organisms::NodeId> WeldedShape::node_of(BodyId b) const {
  for (const auto& [body, node] : nodes) {
    if (body == b) return node;
  }
  return std::nullopt;
}

WeldedShape welded_shape(const World& world, const SceneGeometry& g) {
  WeldedShape s;
  const std::vector<DockedPair> pairs = world.docked_pairs();
  std::deque<std::pair<BodyId, organisms::NodeId>> open;
  for (const DockedPair& p : pairs) {
    if (world.is_socket(p.body)) open.emplace_back(p.newcomer, organisms::Tree::root());
  }
  const organisms::Tree& tree = g.tree();
  while (!open.empty()) {
    const auto [body, node] = open.front();
    open.pop_front();
    s.nodes.emplace_back(body, node);
    const Pose at = world.pose(body), want = g.node_pose(node);
    const double off = std::hypot(at.x - want.x, at.y - want.y);
    if (!s.wrong && (off > kOffCellM || std::abs(wrap_angle(at.heading - want.heading)) > kOffHeadingRad)) {
      s.wrong = fmt::format("the robot welded as node {} is {:.1f} cm from its cell, turned {:.0f} degrees from its "
                            "heading",
                            tree.display_name(node), 100.0 * off,
                            std::abs(wrap_angle(at.heading - want.heading)) * 180.0 / 3.14159265358979323846);
    }
    for (const DockedPair& p : pairs) {
      if (p.body != body) continue;
      const auto side = side_of(p.face);
      const organisms::NodeId child = side ? tree.child(node, *side) : organisms::kNoNode;
      if (child == organisms::kNoNode) {
        if (!s.wrong) {
          s.wrong = fmt::format("a robot is welded on node {}'s {} face, where the shape has no robot",
                                tree.display_name(node), face_name(p.face));
        }
        continue;
      }
      open.emplace_back(p.newcomer, child);
    }
  }
  return s;
}

PropertyMonitor::PropertyMonitor(std::string property, const SceneGeometry& g, double period_s)
    : property_(std::move(property)), geo_(g), period_s_(period_s) {}

bool PropertyMonitor::safety() const {
  return property_ == "no-double-docking" || property_ == "no-overlap" || property_ == "lock-on-sender" ||
         property_ == "shape-correct" || property_ == "beacon-discipline";
}

std::string PropertyMonitor::name_of(const std::vector<RobotView>& robots, BodyId b) const {
  for (const RobotView& r : robots) {
    if (r.body == b) return r.name;
  }
  return fmt::format("body {}", b);
}

PropertyMonitor::FaceWatch& PropertyMonitor::watch(BodyId body, Face f, const World& world) {
  for (FaceWatch& x : faces_) {
    if (x.body == body && x.face == f) return x;
  }
  faces_.push_back({body, f, world.link(body, f).latch, kNoBody, 0});
  return faces_.back();
}

std::optional<std::string> PropertyMonitor::check(const World& world, const std::vector<RobotView>& robots) {
  // The two that the exclusive world makes true by construction: simulate watches them too (physical_checks.cpp).
  if (property_ == "no-double-docking" || property_ == "no-overlap") {
    const std::vector<PhysicalFinding> seen =
        property_ == "no-double-docking" ? double_dockings(world, robots) : overlaps(world, robots);
    if (seen.empty()) return std::nullopt;
    return seen.front().what;
  }
  if (property_ == "lock-on-sender") return lock_on_sender(world, robots);
  if (property_ == "shape-correct") return shape(world, robots);
  if (property_ == "beacon-discipline") return beacons(world, robots);
  return std::nullopt;
}

std::optional<std::string> PropertyMonitor::lock_on_sender(const World& world, const std::vector<RobotView>& robots) {
  // Every organism robot's faces: who sent MSG-DockingReady to it last, and on whom its lock closed.
  for (const RobotView& rec : robots) {
    if (!rec.in_organism()) continue;
    for (Face f : kSiteFaces) {
      FaceWatch& w = watch(rec.body, f, world);
      for (const HeardMessage& m : world.last_readings(rec.body).messages) {
        if (m.message.kind == kind_of(model::Message::DockingReady) && has(m.channels, f)) {
          w.docking_ready_from = m.message.sender;
        }
      }
      const FaceLink& l = world.link(rec.body, f);
      const bool closed_now = l.latch == LatchState::closed && w.last != LatchState::closed;
      w.last = l.latch;
      if (!closed_now || l.partner == w.docking_ready_from) continue;
      return w.docking_ready_from == kNoBody
                 ? fmt::format("robot {}'s {} face locked on {}, which sent it no MSG-DockingReady", rec.name,
                               face_name(f), name_of(robots, l.partner))
                 : fmt::format("robot {}'s {} face locked on {}, but MSG-DockingReady came from {}", rec.name,
                               face_name(f), name_of(robots, l.partner), name_of(robots, w.docking_ready_from));
    }
  }
  return std::nullopt;
}

std::optional<std::string> PropertyMonitor::shape(const World& world, const std::vector<RobotView>& robots) const {
  const WeldedShape s = welded_shape(world, geo_);
  if (s.wrong) return "the welds leave the target: " + *s.wrong;
  // Single entry: a robot's ID is its node id (model/strategy.hpp); the one
  // the welds put at a node must hold that node's, once informed.
  for (const auto& [body, node] : s.nodes) {
    for (const RobotView& r : robots) {
      if (r.body != body || !r.in_organism()) continue;
      const model::OrganismRobot& o = r.controller->robot().organism();
      if (o.informed && o.id != organisms::kNoNode && o.id != node) {
        return fmt::format("{}, welded as node {}, holds ID {}", r.name, geo_.tree().display_name(node),
                           geo_.tree().display_name(o.id));
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> PropertyMonitor::beacons(const World& world, const std::vector<RobotView>& robots) {
  const WeldedShape s = welded_shape(world, geo_);
  const organisms::Tree& tree = geo_.tree();
  for (const RobotView& r : robots) {
    const FaceMask lit = world.beacons(r.body);
    const auto node = s.node_of(r.body);
    if (!node) {
      if (lit != 0) return fmt::format("{}, not welded into the organism, has a beacon lit", r.name);
      continue;
    }
    for (Face f : kFaces) {
      const auto side = side_of(f);
      if (has(lit, f) && (!side || tree.child(*node, *side) == organisms::kNoNode)) {
        return fmt::format("robot {}'s {} face has its beacon lit, and the shape has no site there", r.name,
                           face_name(f));
      }
      if (!side) continue;
      // Filled: a lock closed on the face.
      FaceWatch& w = watch(r.body, f, world);
      const FaceLink& l = world.link(r.body, f);
      w.lit_filled_steps = has(lit, f) && l.latch == LatchState::closed ? w.lit_filled_steps + 1 : 0;
      if (w.lit_filled_steps > kBeaconGraceSteps) {
        return fmt::format("robot {}'s {} face has its beacon lit {:.1f} s after {} locked on it", r.name,
                           face_name(f), w.lit_filled_steps * period_s_, name_of(robots, l.partner));
      }
    }
  }
  return std::nullopt;
}

}  // namespace morphcheck::sim::replay_detail
