// Counterexample traces as a worked run tells them: concrete robot
// names, states before and after, messages delivered or lost; the JSON is
// byte-for-byte the same whatever the thread count, and reads back as written.

#include <gtest/gtest.h>

#include "check_fixture.hpp"
#include "morphcheck/reports/trace.hpp"
#include "morphcheck/reports/trace_builder.hpp"

namespace morphcheck::testing {
namespace {

using properties::PropertyId;

reports::Trace deadlock_trace(int threads) {
  const CheckRun run = run_check({.shape = "B0", .faults = "ir-loss:docking-ready", .threads = threads});
  const auto& o = run.outcome(PropertyId::NoDeadlock);
  EXPECT_TRUE(o.trace.has_value());
  return reports::build_trace(*run.system, *o.trace, PropertyId::NoDeadlock, "B0");
}

TEST(Trace, LostDockingReadyReadsLikeTheWorkedRun) {
  const reports::Trace t = deadlock_trace(1);
  struct Row { const char* robot; const char* before; const char* after; };
  const Row expected[] = {
      {"0", "InOrganism", "Recruitment"},
      {"f1", "Flocking", "LocateBeacon"},
      {"f1", "LocateBeacon", "Alignment"},
      {"f1", "Alignment", "Docking"},
      {"0", "Recruitment (back: broadcasting)", "Recruitment (back: paused)"},
      {"0", "Recruitment (back: paused)", "Recruitment (back: broadcasting)"},
  };
  ASSERT_EQ(t.steps.size(), std::size(expected));
  for (std::size_t i = 0; i < t.steps.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(t.steps[i].index, static_cast<int>(i));
    EXPECT_EQ(t.steps[i].robot, expected[i].robot);
    EXPECT_EQ(t.steps[i].before, expected[i].before);
    EXPECT_EQ(t.steps[i].after, expected[i].after);
  }
  ASSERT_EQ(t.steps[3].messages.size(), 1u);
  EXPECT_EQ(t.steps[3].messages[0].kind, "MSG-DockingReady");
  EXPECT_FALSE(t.steps[3].messages[0].delivered);
  EXPECT_TRUE(t.steps[2].messages[0].delivered);
  EXPECT_EQ(t.config.property, "no-deadlock");
  EXPECT_EQ(t.config.faults, "ir-loss:docking-ready");
  EXPECT_EQ(t.violation, "no transition is enabled and the shape is not finished");
}

TEST(Trace, JsonIsTheSameForAnyThreadCountAndReadsBack) {
  const std::string one = reports::trace_to_json(deadlock_trace(1));
  const std::string two = reports::trace_to_json(deadlock_trace(2));
  EXPECT_EQ(one, two);
  const reports::Trace back = reports::trace_from_json(one, "trace.json");
  EXPECT_EQ(reports::trace_to_json(back), one);
}

TEST(Trace, OrganismCellsAppearWhenARobotDocks) {
  const CheckRun run = run_check({.shape = "BB00", .faults = "bus-loss"});
  const auto& o = run.outcome(PropertyId::NoDeadlock);
  ASSERT_TRUE(o.trace);
  const reports::Trace t = reports::build_trace(*run.system, *o.trace, PropertyId::NoDeadlock, "BB00");
  int with_cells = 0;
  for (const auto& s : t.steps) {
    if (!s.cells) continue;
    ++with_cells;
    ASSERT_EQ(s.cells->size(), 2u);
    EXPECT_EQ(s.cells->at(1).robot, "1");
    EXPECT_EQ(s.cells->at(1).y, -1);
    EXPECT_EQ(s.cells->at(1).heading, "N");
  }
  EXPECT_EQ(with_cells, 1);
  EXPECT_NE(reports::trace_to_text(t).find("organism info lost on the bus"), std::string::npos);
}

}  // namespace
}  // namespace morphcheck::testing
