// The paper's one-shot messages and unacknowledged lock over lossy channels
// (the gaps its conclusion names), against the hardened variant.

#include <gtest/gtest.h>

#include <algorithm>

#include "check_fixture.hpp"
#include "morphcheck/model/label.hpp"
#include "morphcheck/organisms/enumerate.hpp"
#include "morphcheck/organisms/shape_analysis.hpp"

namespace morphcheck::testing {
namespace {

using checker::Verdict;
using properties::PropertyId;

bool trace_has(const checker::Counterexample& cx, model::StepKind kind, bool delivered) {
  return std::any_of(cx.labels.begin(), cx.labels.end(), [&](std::uint64_t bits) {
    const model::Label l = model::Label::unpack(bits);
    return l.kind == kind && l.delivered == delivered;
  });
}

TEST(Faults, LostDockingReadyLeavesTheNewcomerWaitingForEver) {
  for (model::Strategy s : {kSingle, kMultiple}) {
    const CheckRun run = run_check({.shape = "B0", .strategy = s, .faults = "ir-loss:docking-ready"});
    const auto& o = run.outcome(PropertyId::NoDeadlock);
    ASSERT_EQ(o.verdict, Verdict::Violated);
    EXPECT_EQ(o.trace->length(), 6u);
    EXPECT_TRUE(trace_has(*o.trace, model::StepKind::Align, false));
  }
}

TEST(Faults, LostInRangeAloneIsHarmlessWithoutCompetitors) {
  // MSG-InRange only pauses MSG-Recruitment; the lock does not depend on it.
  const CheckRun run = run_check({.shape = "organism2", .strategy = kSingle, .faults = "ir-loss:in-range"});
  EXPECT_TRUE(run.all_hold());
}

TEST(Faults, LostOrganismInfoStopsTheGrowth) {
  const CheckRun run = run_check({.shape = "BB00", .strategy = kMultiple, .faults = "bus-loss"});
  const auto& o = run.outcome(PropertyId::NoDeadlock);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  EXPECT_TRUE(trace_has(*o.trace, model::StepKind::ReceiveInfo, false));
}

TEST(Faults, LostNewRobotAttachedLeavesARobotOutOfStep) {
  // Single entry: the seed misses robot 3's arrival and never opens its left face.
  const CheckRun run = run_check({.shape = "BB00L0", .strategy = kSingle, .faults = "bus-loss"});
  const auto& o = run.outcome(PropertyId::NoDeadlock);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  EXPECT_EQ(run.verdict(PropertyId::ShapeCorrect), Verdict::Holds);
}

TEST(Faults, FailedLockDeadlocksThePaperVariant) {
  const CheckRun run = run_check({.shape = "B0", .faults = "dock-fail"});
  EXPECT_EQ(run.verdict(PropertyId::NoDeadlock), Verdict::Violated);
}

TEST(Faults, StallAfterDockingReadyLocksAnEmptyFace) {
  const CheckRun run = run_check({.shape = "B0", .faults = "stall", .world = kPermissive});
  const auto& o = run.outcome(PropertyId::LockOnSender);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  const model::Label last = model::Label::unpack(o.trace->labels.back());
  EXPECT_EQ(last.kind, model::StepKind::ReceiveDockingReady);
  EXPECT_TRUE(last.phantom);
}

// The hardened variant under every fault but death and crosstalk, with a
// competitor, both strategies.
void expect_hardened_tolerates_every_fault(const char* shape) {
  for (model::Strategy s : {kSingle, kMultiple}) {
    const CheckRun run = run_check({.shape = shape, .strategy = s, .variant = model::Variant::Hardened, .free_robots = 2,
                                    .faults = "ir-loss,bus-loss,dock-fail,stall"});
    EXPECT_TRUE(run.all_hold()) << shape << " " << model::to_string(s);
  }
}

TEST(Faults, HardenedToleratesEveryFaultWithACompetitor) { expect_hardened_tolerates_every_fault("B0"); }

// Labelled slow (tests/checker/CMakeLists.txt): organism 2 at K = 2 under
// four faults is the largest search of this file.
TEST(Faults, HardenedToleratesEveryFaultWithACompetitorOnOrganism2) { expect_hardened_tolerates_every_fault("organism2"); }

// The hardened variant under every fault but death and crosstalk, on every
// shape of up to max_robots robots that both strategies can grow, at K = 2
// and 3; returns the number of checks.
int expect_hardened_holds_on_every_open_shape(std::size_t max_robots) {
  int checked = 0;
  for (std::size_t n = 1; n <= max_robots; ++n) {
    organisms::for_each_tree(n, [&](const organisms::Tree& tree, std::string_view seq) {
      const organisms::ShapeAnalysis a = organisms::analyse_shape(tree, {.explain = false});
      if (!a.embeddable || !a.single_entry_open || !a.multiple_entries_open) return true;
      for (model::Strategy s : {kSingle, kMultiple}) {
        for (int k : {2, 3}) {
          ++checked;
          const CheckRun run = run_check({.shape = std::string(seq), .strategy = s, .variant = model::Variant::Hardened,
                                          .free_robots = k, .faults = "ir-loss,bus-loss,dock-fail,stall"});
          EXPECT_TRUE(run.all_hold()) << seq << " " << model::to_string(s) << " K=" << k;
        }
      }
      return true;
    });
  }
  return checked;
}

TEST(Faults, HardenedHoldsForEveryOpenShapeUpToThreeRobotsUnderEveryFault) {
  EXPECT_EQ(expect_hardened_holds_on_every_open_shape(3), 4 * 16);  // 1 + 3 + 12 shapes, all open
}

// The sweep (labelled slow): 1,248 checks.
TEST(Faults, HardenedHoldsForEveryOpenShapeUpToFiveRobotsUnderEveryFault) {
  EXPECT_EQ(expect_hardened_holds_on_every_open_shape(5), 4 * 312);
}

}  // namespace
}  // namespace morphcheck::testing
