// With competitors (K = 2) the paper's protocol has gaps the paper itself
// admits; the hardened variant closes them. Verdicts and shortest
// counterexample lengths are pinned.

#include <gtest/gtest.h>

#include "check_fixture.hpp"
#include "morphcheck/reports/trace_builder.hpp"

namespace morphcheck::testing {
namespace {

using checker::Verdict;
using properties::PropertyId;

TEST(Competition, PaperLetsASecondRobotDockWhileTheFirstIsDocking) {
  // The beacon stays on until the lock and MSG-Expelling is only sent in
  // Alignment, so nothing stops a second robot once the first is docking.
  for (model::Strategy s : {kSingle, kMultiple}) {
    const CheckRun run = run_check({.shape = "organism2", .strategy = s, .free_robots = 2, .world = kPermissive});
    const auto& o = run.outcome(PropertyId::NoDoubleDocking);
    ASSERT_EQ(o.verdict, Verdict::Violated);
    ASSERT_TRUE(o.trace);
    EXPECT_EQ(o.trace->length(), 7u);
    const reports::Trace t = reports::build_trace(*run.system, *o.trace, PropertyId::NoDoubleDocking, "organism2");
    // Which of the seed's faces comes first depends on the search order.
    EXPECT_TRUE(t.violation.starts_with("2 robots are docking into robot 2's ")) << t.violation;
    EXPECT_EQ(t.steps.back().robot, "f2");
    EXPECT_EQ(t.steps.back().after, "Docking");
  }
}

TEST(Competition, PaperLockCanCloseOnARobotThatWasJostledAway) {
  // With the fault `jostle`, the robot that sent MSG-DockingReady may be
  // knocked out of the docking position before the lock closes on the empty face.
  const CheckRun run = run_check({.shape = "organism2", .strategy = kMultiple, .free_robots = 2, .faults = "jostle",
                                  .world = kPermissive});
  const auto& o = run.outcome(PropertyId::LockOnSender);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  EXPECT_EQ(o.trace->length(), 8u);
  EXPECT_EQ(run.verdict(PropertyId::ShapeCorrect), Verdict::Holds);
  EXPECT_EQ(run.verdict(PropertyId::NoOverlap), Verdict::Holds);
  EXPECT_EQ(run.verdict(PropertyId::BeaconDiscipline), Verdict::Holds);
}

TEST(Competition, PaperSingleEntryWithTwoCompetitorsPinned) {
  const CheckRun run = run_check({.shape = "organism2", .strategy = kSingle, .free_robots = 2, .faults = "jostle",
                                  .world = kPermissive});
  EXPECT_EQ(run.verdict(PropertyId::NoDoubleDocking), Verdict::Violated);
  EXPECT_EQ(run.verdict(PropertyId::LockOnSender), Verdict::Violated);
  EXPECT_EQ(run.verdict(PropertyId::ShapeCorrect), Verdict::Holds);
  EXPECT_EQ(run.verdict(PropertyId::NoDeadlock), Verdict::Violated);
  EXPECT_EQ(run.verdict(PropertyId::NoOverlap), Verdict::Holds);
  EXPECT_EQ(run.verdict(PropertyId::BeaconDiscipline), Verdict::Holds);
  EXPECT_EQ(run.outcome(PropertyId::NoDeadlock).trace->length(), 10u);
}

TEST(Competition, WithoutTheKnockOutOnlyTheDockingRaceRemains) {
  // The phantom lock and the deadlock need a robot knocked out of Docking
  // (the fault `jostle`); the double docking does not. The jostle at the
  // approach cell (the default) and no jostle at all give the same verdicts.
  for (model::Strategy s : {kSingle, kMultiple}) {
    for (bool jostling : {true, false}) {
      const CheckRun run = run_check({.shape = "organism2", .strategy = s, .free_robots = 2, .jostling = jostling, .world = kPermissive});
      EXPECT_EQ(run.verdict(PropertyId::NoDoubleDocking), Verdict::Violated);
      EXPECT_EQ(run.verdict(PropertyId::LockOnSender), Verdict::Holds);
      EXPECT_EQ(run.verdict(PropertyId::NoDeadlock), Verdict::Holds);
    }
  }
}

TEST(Competition, PaperWithThreeCompetitorsPinned) {
  const CheckRun single = run_check({.shape = "organism2", .strategy = kSingle, .free_robots = 3, .faults = "jostle",
                                     .world = kPermissive});
  EXPECT_TRUE(single.result.exhausted);
  EXPECT_EQ(single.result.stats.states, 389274u);
  EXPECT_EQ(single.outcome(PropertyId::NoDoubleDocking).trace->length(), 7u);
  EXPECT_EQ(single.outcome(PropertyId::LockOnSender).trace->length(), 8u);
  EXPECT_EQ(single.outcome(PropertyId::NoDeadlock).trace->length(), 10u);
  EXPECT_EQ(single.verdict(PropertyId::NoOverlap), Verdict::Holds);
  EXPECT_EQ(single.verdict(PropertyId::BeaconDiscipline), Verdict::Holds);
  // Multiple entries, K = 3, stopping once the three violations are found.
  const CheckRun multiple = run_check({.shape = "organism2", .strategy = kMultiple, .free_robots = 3, .faults = "jostle",
                                       .properties = properties::bit(PropertyId::NoDoubleDocking) |
                                                     properties::bit(PropertyId::LockOnSender) |
                                                     properties::bit(PropertyId::NoDeadlock), .world = kPermissive});
  EXPECT_EQ(multiple.outcome(PropertyId::NoDoubleDocking).trace->length(), 7u);
  EXPECT_EQ(multiple.outcome(PropertyId::LockOnSender).trace->length(), 8u);
  EXPECT_EQ(multiple.outcome(PropertyId::NoDeadlock).trace->length(), 28u);
  EXPECT_EQ(multiple.result.stats.states, 284665u);
}

TEST(Competition, HardenedHoldsWhereThePaperFails) {
  for (model::Strategy s : {kSingle, kMultiple}) {
    const CheckRun run = run_check({.shape = "organism2", .strategy = s, .variant = model::Variant::Hardened, .free_robots = 2});
    EXPECT_TRUE(run.all_hold()) << model::to_string(s);
  }
}

TEST(Competition, HardenedSingleEntryWithThreeCompetitorsHolds) {
  const CheckRun run = run_check({.shape = "organism2", .strategy = kSingle, .variant = model::Variant::Hardened, .free_robots = 3});
  EXPECT_TRUE(run.all_hold());
}

}  // namespace
}  // namespace morphcheck::testing
