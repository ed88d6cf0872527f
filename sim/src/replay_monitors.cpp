// The property monitors of the replay (model.md §4 on the concrete run).
// Deadlock and livelock are the engine's (they need the protocol's progress
// and the trace's cycle); the ones here look at bodies and locks.
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "replay_internal.hpp"

namespace morphcheck::sim::replay_detail {

namespace {
// Box2D keeps bodies apart; centres closer than this mean two bodies share a cell.
constexpr double kOverlapM = 0.06;
constexpr std::array<Face, 3> kSiteFaces{Face::back, Face::left, Face::right};
}  // namespace

bool PropertyMonitor::physical() const {
  return property_ == "no-double-docking" || property_ == "no-overlap" || property_ == "lock-on-sender";
}

std::string PropertyMonitor::name_of(const std::vector<RobotView>& robots, BodyId b) const {
  for (const RobotView& r : robots) {
    if (r.body == b) return r.name;
  }
  return fmt::format("body {}", b);
}

std::optional<std::string> PropertyMonitor::check(const World& world, const std::vector<RobotView>& robots) {
  if (property_ == "no-double-docking") {
    // Two bodies at one docking face: two free robots in its capture zone.
    for (const RobotView& rec : robots) {
      if (!rec.in_organism()) continue;
      for (Face f : kSiteFaces) {
        std::vector<std::string> at;
        for (const RobotView& r : robots) {
          if (r.in_organism() || world.dead(r.body) || world.link(r.body, Face::front).latch == LatchState::closed) continue;
          if (world.alignment(r.body, rec.body, f).within_capture) at.push_back(r.name);
        }
        const FaceLink& l = world.link(rec.body, f);
        if (l.latch == LatchState::closed && !at.empty()) at.push_back(name_of(robots, l.partner));
        if (at.size() >= 2) {
          return fmt::format("two bodies at robot {}'s {} face: {}", rec.name, face_name(f), fmt::join(at, " and "));
        }
      }
    }
    // A robot locked at two faces.
    std::vector<int> locked(world.body_count(), 0);
    for (const DockedPair& p : world.docked_pairs()) {
      if (++locked[p.newcomer] > 1) return fmt::format("{} locked at two faces", name_of(robots, p.newcomer));
    }
    return std::nullopt;
  }
  if (property_ == "no-overlap") {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const Pose a = world.pose(robots[i].body);
      if (world.socket() != kNoBody) {
        const Pose s = world.pose(world.socket());
        if (std::hypot(a.x - s.x, a.y - s.y) < kOverlapM) return fmt::format("{} overlaps the socket", robots[i].name);
      }
      for (std::size_t j = i + 1; j < robots.size(); ++j) {
        const Pose b = world.pose(robots[j].body);
        if (std::hypot(a.x - b.x, a.y - b.y) < kOverlapM) {
          return fmt::format("{} and {} share a cell ({:.1f} cm apart)", robots[i].name, robots[j].name,
                             100.0 * std::hypot(a.x - b.x, a.y - b.y));
        }
      }
    }
    return std::nullopt;
  }
  if (property_ == "lock-on-sender") {
    // Every organism robot's faces: who sent MSG-DockingReady to it last, and on whom its lock closed.
    for (const RobotView& rec : robots) {
      if (!rec.in_organism()) continue;
      for (Face f : kSiteFaces) {
        FaceWatch* w = nullptr;
        for (FaceWatch& x : faces_) {
          if (x.body == rec.body && x.face == f) w = &x;
        }
        if (w == nullptr) {
          faces_.push_back({rec.body, f, world.link(rec.body, f).latch, kNoBody});
          w = &faces_.back();
        }
        for (const HeardMessage& m : world.last_readings(rec.body).messages) {
          if (m.message.kind == kind_of(model::Message::DockingReady) && has(m.channels, f)) {
            w->docking_ready_from = m.message.sender;
          }
        }
        const FaceLink& l = world.link(rec.body, f);
        const bool closed_now = l.latch == LatchState::closed && w->last != LatchState::closed;
        w->last = l.latch;
        if (!closed_now) continue;
        if (l.partner != w->docking_ready_from) {
          return w->docking_ready_from == kNoBody
                     ? fmt::format("robot {}'s {} face locked on {}, which sent it no MSG-DockingReady", rec.name,
                                   face_name(f), name_of(robots, l.partner))
                     : fmt::format("robot {}'s {} face locked on {}, but MSG-DockingReady came from {}", rec.name,
                                   face_name(f), name_of(robots, l.partner), name_of(robots, w->docking_ready_from));
        }
      }
    }
    return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace morphcheck::sim::replay_detail
