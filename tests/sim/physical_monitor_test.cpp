// simulate's physical monitors (docs/simulation.md, "Physical monitors"):
// no-double-docking and no-overlap judged on bodies and latches. A clean run
// shows neither; a placement physics would not make (two bodies put at one
// face's docking position) shows both, each once while it lasts.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "morphcheck/sim/experiment.hpp"
#include "morphcheck/sim/physical_monitor.hpp"
#include "small_experiment.hpp"

namespace morphcheck::sim {
namespace {

TEST(PhysicalMonitor, ACleanRunHasNoViolation) {
  Experiment e(small_experiment(model::Strategy::MultipleEntries, 7, 600.0));
  PhysicalMonitor m(e);
  while (e.step()) m.observe();
  EXPECT_EQ(m.violations().size(), 0u);
  EXPECT_EQ(m.periods_checked(), e.world().steps() - 1);
  EXPECT_DOUBLE_EQ(m.overlap_tolerance_m(), 0.01);
  ASSERT_FALSE(e.cycles().empty());
  EXPECT_TRUE(e.cycles().front().finished_s.has_value());  // it did assemble: there were dockings to watch
}

/// Runs until the seed is in the organism; returns it.
BodyId run_to_seed(Experiment& e, PhysicalMonitor& m) {
  while (e.step()) {
    m.observe();
    for (const ExperimentEvent& ev : e.events()) {
      if (ev.kind == ExperimentEvent::Kind::SeedChosen) return ev.robot;
    }
  }
  return kNoBody;
}

TEST(PhysicalMonitor, TwoBodiesPlacedAtOneDockingPositionAreReportedOnce) {
  Experiment e(small_experiment(model::Strategy::SingleEntry, 7, 600.0));
  PhysicalMonitor m(e);
  const BodyId seed = run_to_seed(e, m);
  ASSERT_NE(seed, kNoBody);
  ASSERT_TRUE(m.violations().empty());
  // The seed's back child's cell (on the grid: p - h, facing h), and a second body 1.5 cm beside it.
  const Pose s = e.world().pose(seed);
  const double side = e.world().def().robot_side_m;
  const Pose at{s.x - side * std::cos(s.heading), s.y - side * std::sin(s.heading), s.heading};
  const Pose beside{at.x - 0.015 * std::sin(s.heading), at.y + 0.015 * std::cos(s.heading), s.heading};
  std::vector<BodyId> free;
  for (BodyId b = 0; b < 8 && free.size() < 2; ++b) {
    if (!e.controller(b).robot().in_organism()) free.push_back(b);
  }
  ASSERT_EQ(free.size(), 2u);
  e.world().place(free[0], at);
  e.world().place(free[1], beside);
  const double t = e.world().time_s();
  m.observe();
  m.observe();  // still there: not reported again
  ASSERT_EQ(m.violations().size(), 2u);
  const PhysicalViolation& dd = m.violations()[0];
  EXPECT_EQ(dd.property, "no-double-docking");
  EXPECT_EQ(dd.robots, free);
  EXPECT_DOUBLE_EQ(dd.time_s, t);
  EXPECT_EQ(dd.cycle, 1);
  EXPECT_EQ(dd.what, fmt::format("two bodies at robot {}'s back face: robot {} and robot {}", seed, free[0], free[1]));
  const PhysicalViolation& ov = m.violations()[1];
  EXPECT_EQ(ov.property, "no-overlap");
  EXPECT_EQ(ov.robots, free);
  EXPECT_EQ(ov.what, fmt::format("robot {} and robot {} overlap by 6.5 cm", free[0], free[1]));
}

TEST(PhysicalMonitor, ABodyPressedIntoTheSocketBeyondTheToleranceOverlapsIt) {
  Experiment e(small_experiment(model::Strategy::SingleEntry, 7, 600.0));
  PhysicalMonitor m(e);
  const Pose socket = e.world().pose(e.world().socket());
  const double side = e.world().def().robot_side_m;
  // Flush against the socket's east face: a contact, not an overlap; 1.5 cm into it: an overlap.
  e.world().place(3, Pose{socket.x + side, socket.y, 0.0});
  m.observe();
  EXPECT_TRUE(m.violations().empty());
  e.world().place(3, Pose{socket.x + side - 0.015, socket.y, 0.0});
  m.observe();
  ASSERT_EQ(m.violations().size(), 1u);
  EXPECT_EQ(m.violations()[0].what, "robot 3 and the socket overlap by 1.5 cm");
  EXPECT_EQ(m.violations()[0].robots, (std::vector<BodyId>{3, e.world().socket()}));
}

}  // namespace
}  // namespace morphcheck::sim
