// Bugs planted in the protocol core on purpose: each must be caught by the
// property it breaks, while the unmutated protocol holds on the same instance.

#include <gtest/gtest.h>

#include "check_fixture.hpp"
#include "morphcheck/checker/liveness.hpp"

namespace morphcheck::testing {
namespace {

using checker::Verdict;
using model::Mutation;
using properties::PropertyId;

struct Case {
  Mutation mutation;
  model::Strategy strategy;
  PropertyId caught_by;
};

TEST(Mutations, EachPlantedBugIsCaught) {
  const Case cases[] = {
      {Mutation::BeaconStaysOn, kSingle, PropertyId::BeaconDiscipline},
      {Mutation::BeaconStaysOn, kMultiple, PropertyId::BeaconDiscipline},
      {Mutation::WrongBranch, kMultiple, PropertyId::ShapeCorrect},
      {Mutation::IdOffByOne, kSingle, PropertyId::ShapeCorrect},
      {Mutation::MissingTurnGuard, kSingle, PropertyId::BeaconDiscipline},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(model::to_string(c.mutation)) + " " + std::string(model::to_string(c.strategy)));
    ASSERT_TRUE(run_check({.shape = "organism2", .strategy = c.strategy}).all_hold());
    const CheckRun run = run_check({.shape = "organism2", .strategy = c.strategy, .mutation = c.mutation});
    const auto& o = run.outcome(c.caught_by);
    EXPECT_EQ(o.verdict, Verdict::Violated);
    EXPECT_TRUE(o.trace.has_value());
  }
}

/// One planted bug per property, caught in the default world (exclusive,
/// no faults), on an instance that does not depend on jostling: the verdict
/// and the length of the shortest counterexample are pinned
/// (docs/checker.md, "Planted bugs").
struct Catch {
  Mutation mutation;
  const char* shape;
  model::Strategy strategy;
  int k;
  PropertyId property;
  std::size_t length;
};

TEST(Mutations, EverySafetyPropertyHasAMutantThatIsCaught) {
  const Catch cases[] = {
      {Mutation::BeaconStaysOn, "B0", kMultiple, 2, PropertyId::NoDoubleDocking, 9},
      {Mutation::BeaconStaysOn, "B0", kMultiple, 2, PropertyId::NoOverlap, 9},
      {Mutation::LockOnInRange, "B0", kMultiple, 1, PropertyId::LockOnSender, 4},
      {Mutation::MissingTurnGuard, "organism2", kSingle, 1, PropertyId::ShapeCorrect, 5},
      {Mutation::BeaconStaysOn, "B0", kMultiple, 1, PropertyId::BeaconDiscipline, 5},
      // deaf-while-paused deadlocked B0 only in the paper's FSM: the give-up recovers it.
      {Mutation::LockOnInRange, "B0", kMultiple, 1, PropertyId::NoDeadlock, 5},
  };
  for (const Catch& c : cases) {
    const std::string name = std::string(properties::info(c.property).name);
    SCOPED_TRACE(name + ": " + std::string(model::to_string(c.mutation)) + " on " + c.shape);
    const RunSpec spec{.shape = c.shape, .strategy = c.strategy, .free_robots = c.k, .properties = properties::bit(c.property)};
    ASSERT_EQ(run_check(spec).verdict(c.property), Verdict::Holds);
    RunSpec mutant = spec;
    mutant.mutation = c.mutation;
    const CheckRun run = run_check(mutant);
    const auto& o = run.outcome(c.property);
    ASSERT_EQ(o.verdict, Verdict::Violated);
    ASSERT_TRUE(o.trace.has_value());
    EXPECT_EQ(o.trace->length(), c.length);
  }
}

TEST(Mutations, DeafWhilePausedIsAFairLivelockWithTheGiveUpAndADeadlockWithout) {
  // Paper: the recruiter hears MSG-DockingReady only while it broadcasts.
  // With the stuck-docking give-up (the default) the newcomer whose
  // MSG-DockingReady went unheard gives up and tries again, and may be
  // unheard again, for ever: nothing deadlocks, completion stays reachable,
  // and eventually-assembled fails on a lasso. In the paper's FSM (give-up
  // off) it waits in Docking for ever (a run of eventually-assembled that
  // stops); with a competitor, the competitor keeps hearing MSG-Recruitment
  // and giving up at the blocked site, so completion is out of reach.
  struct Live {
    int k;
    model::DockingGiveUp give_up;
    std::string_view property;
    std::size_t length;
    bool lasso;
  };
  const Live cases[] = {
      {1, model::DockingGiveUp::AfterDelivery, checker::kEventuallyAssembled, 9, true},
      {1, model::DockingGiveUp::Off, checker::kEventuallyAssembled, 7, false},
      {2, model::DockingGiveUp::Off, checker::kAlwaysAssemblable, 6, false},
  };
  for (const Live& c : cases) {
    SCOPED_TRACE(std::string(c.property) + " K=" + std::to_string(c.k) + " give-up " + std::string(model::to_string(c.give_up)));
    for (const Mutation m : {Mutation::None, Mutation::DeafWhilePaused}) {
      const CheckRun run = run_check({.shape = "B0", .mutation = m, .free_robots = c.k, .max_states = 1,
                                      .docking_give_up = c.give_up});
      checker::LivenessDef what;
      what.metrics = false;
      const checker::LivenessResult r = checker::check_liveness(*run.system, checker::CheckDef{}, what);
      for (const checker::LivenessOutcome& o : r.outcomes) {
        if (o.property != c.property) continue;
        if (m == Mutation::None) {
          EXPECT_EQ(o.verdict, Verdict::Holds);
          continue;
        }
        ASSERT_EQ(o.verdict, Verdict::Violated);
        ASSERT_TRUE(o.trace.has_value());
        EXPECT_EQ(o.trace->length(), c.length);
        EXPECT_EQ(o.trace->loop_start.has_value(), c.lasso);
      }
    }
  }
  // With the give-up nothing deadlocks, at K = 1 or 2.
  for (int k : {1, 2}) {
    EXPECT_EQ(run_check({.shape = "B0", .mutation = Mutation::DeafWhilePaused, .free_robots = k,
                         .properties = properties::bit(PropertyId::NoDeadlock)})
                  .verdict(PropertyId::NoDeadlock),
              Verdict::Holds);
  }
}

TEST(Mutations, LockOnInRangeLeavesB0Unassemblable) {
  // The lock closes on MSG-InRange, before the newcomer docks: always-assemblable's catch in the default world.
  const CheckRun run = run_check({.shape = "B0", .mutation = Mutation::LockOnInRange, .max_states = 1});
  checker::LivenessDef what;
  what.metrics = false;
  for (const checker::LivenessOutcome& o : checker::check_liveness(*run.system, checker::CheckDef{}, what).outcomes) {
    if (o.property != checker::kAlwaysAssemblable) continue;
    ASSERT_EQ(o.verdict, Verdict::Violated);
    ASSERT_TRUE(o.trace.has_value());
    EXPECT_EQ(o.trace->length(), 4u);
  }
}

TEST(Mutations, BeaconOffOnPauseIsALivelockOnlyEventuallyAssembledSees) {
  // Paper: the beacon goes off with MSG-Recruitment when MSG-InRange pauses
  // the face. A newcomer that has not aligned by then loses the beacon and
  // starts again when T_i runs out, for ever; it could have aligned each
  // time, so completion stays reachable and nothing deadlocks: every safety
  // property and always-assemblable hold, and eventually-assembled fails
  // under weak fairness only (the aligning step is enabled infinitely often
  // but never continuously).
  const CheckRun run = run_check({.shape = "B0", .mutation = Mutation::BeaconOffOnPause});
  EXPECT_TRUE(run.all_hold());
  for (const checker::Fairness fairness : {checker::Fairness::Weak, checker::Fairness::Strong}) {
    checker::LivenessDef what;
    what.metrics = false;
    what.fairness = fairness;
    const checker::LivenessResult r = checker::check_liveness(*run.system, checker::CheckDef{}, what);
    for (const checker::LivenessOutcome& o : r.outcomes) {
      SCOPED_TRACE(o.property);
      const bool caught = o.property == checker::kEventuallyAssembled && fairness == checker::Fairness::Weak;
      ASSERT_EQ(o.verdict, caught ? Verdict::Violated : Verdict::Holds);
      if (!caught) continue;
      ASSERT_TRUE(o.trace.has_value());
      EXPECT_EQ(o.trace->length(), 6);
      EXPECT_TRUE(o.trace->loop_start.has_value());
    }
  }
}

TEST(Mutations, WrongBranchHandsRobotFiveItsSiblingsBranch) {
  const CheckRun run = run_check({.shape = "organism2", .strategy = kMultiple, .mutation = Mutation::WrongBranch});
  // Robot 2 hands its back child the left branch's inner part.
  const auto five = run.model->instance().target.find_by_name("5");
  ASSERT_TRUE(five);
  EXPECT_EQ(run.model->node_sequence(*five), "B0");
}

}  // namespace
}  // namespace morphcheck::testing
