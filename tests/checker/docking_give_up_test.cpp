// The controller's stuck-docking give-up as a rule of the model
// (docs/model-semantics.md, "The give-up"): when it may fire in each form,
// that it is the robot's own step and no fault, and what it does to the
// paper variant's lost MSG-DockingReady (docs/findings.md F5).

#include <gtest/gtest.h>

#include "check_fixture.hpp"
#include "model_steps.hpp"
#include "morphcheck/model/label.hpp"

namespace morphcheck::testing {
namespace {

using checker::Verdict;
using model::DockingGiveUp;
using properties::PropertyId;

/// How many transitions of the instance's reachable graph are give-ups.
int give_ups(const CheckRun& run) {
  int n = 0;
  auto ex = run.system->make_expander();
  checker::test::for_each_reachable(*run.system, [&](const std::vector<std::uint64_t>& s) {
    for (const auto& [next, label] : checker::test::successors_of(*run.system, *ex, s)) {
      if (model::Label::unpack(label).kind == model::StepKind::GiveUp) ++n;
    }
  });
  return n;
}

TEST(DockingGiveUp, ALostDockingReadyNoLongerDeadlocksB0) {
  // F5 with the default: the robot whose MSG-DockingReady was lost gives
  // up, recovers and tries again, as the controller does in Box2D.
  const CheckRun run = run_check({.faults = "ir-loss:docking-ready"});
  EXPECT_TRUE(run.all_hold());
  EXPECT_EQ(run.result.stats.states, 27u);
  EXPECT_EQ(run.result.stats.transitions, 51u);
  EXPECT_GT(give_ups(run), 0);
}

TEST(DockingGiveUp, OffIsThePapersFsmAndF5IsBack) {
  const CheckRun run = run_check({.faults = "ir-loss:docking-ready", .docking_give_up = DockingGiveUp::Off});
  const auto& o = run.outcome(PropertyId::NoDeadlock);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  ASSERT_TRUE(o.trace);
  EXPECT_EQ(o.trace->length(), 6u);
  EXPECT_EQ(run.result.stats.states, 15u);
  EXPECT_EQ(run.result.stats.transitions, 20u);
  EXPECT_EQ(give_ups(run), 0);
}

TEST(DockingGiveUp, AfterDeliveryNeverFiresWhileTheLockIsStillToCome) {
  // Without a fault every MSG-DockingReady is delivered and closes its lock
  // on the robot: the default give-up changes nothing (organism 2, single
  // entry, K = 2: the same 6,900 states as the paper's FSM).
  for (DockingGiveUp g : {DockingGiveUp::AfterDelivery, DockingGiveUp::Off}) {
    const CheckRun run = run_check({.shape = "organism2", .strategy = model::Strategy::SingleEntry, .free_robots = 2,
                                    .docking_give_up = g});
    EXPECT_TRUE(run.all_hold()) << model::to_string(g);
    EXPECT_EQ(run.result.stats.states, 6900u) << model::to_string(g);
    EXPECT_EQ(run.result.stats.transitions, 24715u) << model::to_string(g);
  }
  EXPECT_EQ(give_ups(run_check({.free_robots = 2})), 0);
}

TEST(DockingGiveUp, AFailedLockLetsTheRobotGiveUp) {
  // dock-fail consumes paper's one MSG-DockingReady: the F9 deadlock is gone.
  const CheckRun off = run_check({.faults = "dock-fail", .docking_give_up = DockingGiveUp::Off});
  EXPECT_EQ(off.verdict(PropertyId::NoDeadlock), Verdict::Violated);
  const CheckRun run = run_check({.faults = "dock-fail"});
  EXPECT_TRUE(run.all_hold());
  EXPECT_GT(give_ups(run), 0);
}

TEST(DockingGiveUp, AnyTimeLeavesTheOneShotInFlightForAPhantomLock) {
  // The untimed form gives up with MSG-DockingReady still in flight; its
  // delivery then closes the lock on an empty docking position.
  const CheckRun run = run_check({.docking_give_up = DockingGiveUp::AnyTime});
  EXPECT_EQ(run.verdict(PropertyId::LockOnSender), Verdict::Violated);
  EXPECT_GT(give_ups(run), 0);
}

TEST(DockingGiveUp, HardenedGivesUpOnlyWhereNoLockIsComing) {
  // Hardened repeats MSG-DockingReady to a face reserved for it: without a
  // fault the lock always comes, with dock-fail it may never.
  const auto hardened = model::Variant::Hardened;
  EXPECT_EQ(give_ups(run_check({.variant = hardened, .free_robots = 2})), 0);
  EXPECT_GT(give_ups(run_check({.variant = hardened, .faults = "dock-fail"})), 0);
}

TEST(DockingGiveUp, IsTheRobotsOwnStepNotAFault) {
  model::Label l;
  l.kind = model::StepKind::GiveUp;
  EXPECT_FALSE(model::is_fault_step(l));
  EXPECT_EQ(model::step_kind_name(l.kind), "give-up");
  const CheckRun run = run_check({.faults = "ir-loss:docking-ready"});
  EXPECT_NE(run.system->fairness_class(l.pack()), checker::ProtocolSystem::kUnconstrained);
}

}  // namespace
}  // namespace morphcheck::testing
