// The liveness engine on hand-made systems whose answers are worked out by
// hand in the comments.

#include <gtest/gtest.h>

#include <cmath>

#include "morphcheck/checker/liveness.hpp"
#include "toy_system.hpp"

namespace morphcheck::checker {
namespace {

using testing::ToySystem;

LivenessResult check(const ToySystem& sys, Fairness fairness) {
  LivenessDef what;
  what.fairness = fairness;
  return check_liveness(sys, CheckDef{}, what);
}

const LivenessOutcome& outcome(const LivenessResult& r, std::string_view name) {
  for (const auto& o : r.outcomes) if (o.property == name) return o;
  throw std::logic_error("no such outcome");
}

/// Every step of the trace is a step of the system, it starts at the
/// initial state, and a lasso's last step returns to states[loop_start].
void expect_real_run(const ToySystem& sys, const Counterexample& cx) {
  ASSERT_EQ(cx.states.size(), cx.labels.size() + 1);
  EXPECT_EQ(cx.states.front()[0], 0u);
  for (std::size_t i = 0; i < cx.labels.size(); ++i) {
    EXPECT_TRUE(sys.has_step(cx.states[i][0], cx.labels[i], cx.states[i + 1][0])) << "step " << i;
  }
  if (cx.loop_start) {
    ASSERT_LT(*cx.loop_start, cx.states.size() - 1) << "a cycle has at least one step";
    EXPECT_EQ(cx.states.back(), cx.states[*cx.loop_start]);
  }
  for (const auto& s : cx.states) EXPECT_FALSE(sys.is_goal(s.data())) << "an unfinished run never meets the goal";
}

TEST(LivenessToy, ChainToTheGoalHoldsWithTwoStepsExpected) {
  // 0 -> 1 -> 2 (goal)
  const ToySystem sys({{0, 1, 100}, {1, 2, 100}}, {2});
  for (Fairness f : {Fairness::None, Fairness::Weak, Fairness::Strong}) {
    const LivenessResult r = check(sys, f);
    ASSERT_TRUE(r.exhausted);
    EXPECT_EQ(outcome(r, kAlwaysAssemblable).verdict, Verdict::Holds);
    EXPECT_EQ(outcome(r, kEventuallyAssembled).verdict, Verdict::Holds);
    EXPECT_EQ(r.metrics.fewest_steps, 2u);
    EXPECT_TRUE(r.metrics.almost_sure);
    EXPECT_DOUBLE_EQ(r.metrics.expected_steps, 2.0);
  }
}

TEST(LivenessToy, CycleWithoutGoalViolatesBothWithALasso) {
  // 0 -> 1 -> 0, no goal at all: the initial state already cannot finish.
  const ToySystem sys({{0, 1, 100}, {1, 0, 200}}, {});
  const LivenessResult r = check(sys, Fairness::Strong);
  const auto& always = outcome(r, kAlwaysAssemblable);
  EXPECT_EQ(always.verdict, Verdict::Violated);
  ASSERT_TRUE(always.trace);
  EXPECT_EQ(always.trace->length(), 0u);
  const auto& eventually = outcome(r, kEventuallyAssembled);
  ASSERT_EQ(eventually.verdict, Verdict::Violated);
  ASSERT_TRUE(eventually.trace);
  ASSERT_TRUE(eventually.trace->loop_start);
  EXPECT_EQ(*eventually.trace->loop_start, 0u);
  EXPECT_EQ(eventually.trace->length(), 2u);
  expect_real_run(sys, *eventually.trace);
  EXPECT_FALSE(r.metrics.almost_sure);
  EXPECT_TRUE(std::isinf(r.metrics.expected_steps));
}

TEST(LivenessToy, SelfLoopBesideTheGoalIsUnfairUnderWeakFairness) {
  // 0 -a-> 0 and 0 -b-> 1 (goal). b is enabled in every state of the cycle
  // and never taken on it: unfair under weak (and strong) fairness.
  const ToySystem sys({{0, 0, 100}, {0, 1, 200}}, {1});
  EXPECT_EQ(outcome(check(sys, Fairness::None), kEventuallyAssembled).verdict, Verdict::Violated);
  EXPECT_EQ(outcome(check(sys, Fairness::Weak), kEventuallyAssembled).verdict, Verdict::Holds);
  EXPECT_EQ(outcome(check(sys, Fairness::Strong), kEventuallyAssembled).verdict, Verdict::Holds);
  const LivenessResult r = check(sys, Fairness::None);
  EXPECT_EQ(outcome(r, kAlwaysAssemblable).verdict, Verdict::Holds);
  const auto& lasso = *outcome(r, kEventuallyAssembled).trace;
  expect_real_run(sys, lasso);
  EXPECT_EQ(lasso.length(), 1u);  // the self-loop
  // A fair coin: 2 steps expected.
  EXPECT_NEAR(r.metrics.expected_steps, 2.0, 1e-6);
}

TEST(LivenessToy, NoFairnessForcesAFault) {
  // 0 -a-> 0 and 0 -fault-> 1 (goal): the only way to the goal is a fault,
  // enabled all along the self-loop. Fairness owes no fault, so the self-loop
  // is fair under weak and strong fairness alike.
  const std::uint64_t fault = testing::kFaultClass * 100;
  const ToySystem forced({{0, 0, 100}, {0, 1, fault}}, {1});
  for (Fairness f : {Fairness::Weak, Fairness::Strong}) {
    const LivenessResult r = check(forced, f);
    const auto& o = outcome(r, kEventuallyAssembled);
    ASSERT_EQ(o.verdict, Verdict::Violated) << to_string(f);
    ASSERT_TRUE(o.trace && o.trace->loop_start);
    expect_real_run(forced, *o.trace);
    EXPECT_EQ(o.trace->length(), 1u);  // the self-loop, the fault never taken
  }
  // 0 -fault-> 0 and 0 -b-> 1 (goal): a fault repeated for ever serves no
  // class, so b, enabled all along and never taken, makes the cycle unfair
  // (a copy lost for ever while the delivery stays enabled).
  const ToySystem lossy({{0, 0, fault}, {0, 1, 200}}, {1});
  EXPECT_EQ(outcome(check(lossy, Fairness::None), kEventuallyAssembled).verdict, Verdict::Violated);
  EXPECT_EQ(outcome(check(lossy, Fairness::Weak), kEventuallyAssembled).verdict, Verdict::Holds);
  EXPECT_EQ(outcome(check(lossy, Fairness::Strong), kEventuallyAssembled).verdict, Verdict::Holds);
}

TEST(LivenessToy, IntermittentlyEnabledStepSeparatesWeakFromStrong) {
  // 0 -a-> 1 -a-> 0, and 0 -b-> 2 (goal): b is enabled in 0 but not in 1, so
  // the cycle is weakly fair (b is not continuously enabled) but not
  // strongly fair (b is enabled infinitely often).
  const ToySystem sys({{0, 1, 100}, {1, 0, 101}, {0, 2, 200}}, {2});
  const LivenessResult weak = check(sys, Fairness::Weak);
  const auto& o = outcome(weak, kEventuallyAssembled);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  ASSERT_TRUE(o.trace && o.trace->loop_start);
  expect_real_run(sys, *o.trace);
  EXPECT_EQ(o.trace->length(), 2u);
  EXPECT_EQ(outcome(check(sys, Fairness::Strong), kEventuallyAssembled).verdict, Verdict::Holds);
  EXPECT_EQ(outcome(weak, kAlwaysAssemblable).verdict, Verdict::Holds);
}

TEST(LivenessToy, StrongFairnessRefinesAComponentDownToAFairCycle) {
  // One component {0, 1, 2}: 0 -c1-> 1, 1 -c2-> 0, 1 -c2-> 2, 2 -c2-> 1,
  // 2 -c4-> 3 (goal). c4 is enabled in 2 and never taken inside, so 2 goes;
  // in {0, 1} every enabled class (c1 in 0, c2 in 1) is taken: the cycle
  // 0 -> 1 -> 0 is strongly fair and never finishes.
  const ToySystem sys({{0, 1, 100}, {1, 0, 200}, {1, 2, 201}, {2, 1, 202}, {2, 3, 400}}, {3});
  const LivenessResult r = check(sys, Fairness::Strong);
  const auto& o = outcome(r, kEventuallyAssembled);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  ASSERT_TRUE(o.trace && o.trace->loop_start);
  expect_real_run(sys, *o.trace);
  for (const auto& s : o.trace->states) EXPECT_NE(s[0], 2u) << "state 2 cannot be on a strongly fair cycle";
  // Make 1 -> 2 a class of its own: then 1 also enables an untaken class,
  // and nothing fair is left.
  const ToySystem sys2({{0, 1, 100}, {1, 0, 200}, {1, 2, 300}, {2, 1, 202}, {2, 3, 400}}, {3});
  EXPECT_EQ(outcome(check(sys2, Fairness::Strong), kEventuallyAssembled).verdict, Verdict::Holds);
  EXPECT_EQ(outcome(check(sys2, Fairness::Weak), kEventuallyAssembled).verdict, Verdict::Violated);
}

TEST(LivenessToy, ALassoWithAPrefix) {
  // 0 -> 1 -> 2 -> 1 (a cycle after one step), 0 -> 3 (goal), and 4 -> 4
  // behind the goal, where no unfinished run can be.
  const ToySystem sys({{0, 1, 100}, {1, 2, 200}, {2, 1, 300}, {0, 3, 400}, {3, 4, 500}, {4, 4, 500}}, {3});
  const LivenessResult r = check(sys, Fairness::None);
  const auto& o = outcome(r, kEventuallyAssembled);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  ASSERT_TRUE(o.trace && o.trace->loop_start);
  EXPECT_EQ(*o.trace->loop_start, 1u);
  EXPECT_EQ(o.trace->length(), 3u);  // 0 -> 1, then 1 -> 2 -> 1
  expect_real_run(sys, *o.trace);
  // States behind the goal do not count: always-assemblable fails there,
  // eventually-assembled does not look.
  EXPECT_EQ(outcome(r, kAlwaysAssemblable).verdict, Verdict::Violated);
}

TEST(LivenessToy, ASelfLoopAfterAPrefixIsALassoOfOneStep) {
  // 0 -> 1, 1 -> 1 (the only step of 1), 0 -> 2 (goal). A state whose only
  // step is a self-loop is a cycle (a strongly connected component of one
  // state with an edge inside), not a run that stops: under every fairness
  // the answer is a lasso of one step after a prefix of one. (Once filed as
  // a known bug; it did not reproduce, and liveness_random_test.cpp checks
  // self-loops against a brute force.)
  const ToySystem loop({{0, 1, 100}, {1, 1, 200}, {0, 2, 300}}, {2});
  for (Fairness f : {Fairness::None, Fairness::Weak, Fairness::Strong}) {
    SCOPED_TRACE(to_string(f));
    const LivenessResult rl = check(loop, f);
    const auto& l = outcome(rl, kEventuallyAssembled);
    ASSERT_EQ(l.verdict, Verdict::Violated);
    ASSERT_TRUE(l.trace && l.trace->loop_start);
    EXPECT_EQ(*l.trace->loop_start, 1u);
    EXPECT_EQ(l.trace->length(), 2u);
    EXPECT_EQ(l.trace->labels.back(), 200u);
    expect_real_run(loop, *l.trace);
    EXPECT_EQ(l.reason.find("stops"), std::string::npos) << l.reason;
    EXPECT_NE(l.reason.find("a cycle of 1 step "), std::string::npos) << l.reason;
  }
  // At the initial state: the lasso is the self-loop alone.
  const ToySystem at_start({{0, 0, 100}}, {});
  const LivenessResult rs = check(at_start, Fairness::Strong);
  const auto& s = outcome(rs, kEventuallyAssembled);
  ASSERT_TRUE(s.trace && s.trace->loop_start);
  EXPECT_EQ(*s.trace->loop_start, 0u);
  EXPECT_EQ(s.trace->length(), 1u);
  // A state without any step, beside the goal, is a run that stops.
  const ToySystem stop({{0, 1, 100}, {0, 2, 300}}, {2});
  const LivenessResult rd = check(stop, Fairness::None);
  const auto& d = outcome(rd, kEventuallyAssembled);
  ASSERT_TRUE(d.trace);
  EXPECT_FALSE(d.trace->loop_start);
}

TEST(LivenessToy, ADeadEndViolatesWithAFiniteRun) {
  // 0 -> 1 (no successors, not the goal) and 0 -> 2 (goal).
  const ToySystem sys({{0, 1, 100}, {0, 2, 200}}, {2});
  const LivenessResult r = check(sys, Fairness::Strong);
  const auto& always = outcome(r, kAlwaysAssemblable);
  ASSERT_EQ(always.verdict, Verdict::Violated);
  ASSERT_EQ(always.trace->length(), 1u);
  EXPECT_EQ(always.trace->states.back()[0], 1u);
  const auto& eventually = outcome(r, kEventuallyAssembled);
  ASSERT_EQ(eventually.verdict, Verdict::Violated);
  EXPECT_FALSE(eventually.trace->loop_start);
  expect_real_run(sys, *eventually.trace);
  EXPECT_FALSE(r.metrics.almost_sure);
}

TEST(LivenessToy, DockingRoundsFewestAndMost) {
  // 0 -r-> 1 -> 3 (goal) and 0 -r-> 2 -r-> 3: fewest 1 round, most 2; the
  // cycle 1 <-> 4 carries no round and leaves "most" bounded.
  const ToySystem sys({{0, 1, 199}, {1, 3, 100}, {0, 2, 199}, {2, 3, 299}, {1, 4, 100}, {4, 1, 100}}, {3});
  const LivenessResult r = check(sys, Fairness::Weak);
  EXPECT_EQ(r.metrics.fewest_rounds, 1u);
  EXPECT_EQ(r.metrics.most_rounds, 2u);
  EXPECT_EQ(r.metrics.fewest_steps, 2u);
}

TEST(LivenessToy, AStateLimitGivesIncompleteNeverHolds) {
  std::vector<testing::ToyEdge> chain;
  for (std::uint64_t i = 0; i < 100; ++i) chain.push_back({i, i + 1, 100});
  const ToySystem sys(chain, {100});
  CheckDef def;
  def.max_states = 10;
  const LivenessResult r = check_liveness(sys, def, LivenessDef{});
  EXPECT_FALSE(r.exhausted);
  EXPECT_EQ(r.incomplete_reason, "state limit reached");
  for (const auto& o : r.outcomes) EXPECT_EQ(o.verdict, Verdict::Incomplete);
  EXPECT_FALSE(r.metrics.computed);
}

TEST(LivenessToy, ReportsTheStoredGraph) {
  const ToySystem sys({{0, 1, 100}, {1, 2, 100}, {0, 2, 100}}, {2});
  const LivenessResult r = check(sys, Fairness::Weak);
  EXPECT_EQ(r.stats.states, 3u);
  EXPECT_EQ(r.stats.edges, 3u);
  EXPECT_EQ(r.stats.goal_states, 1u);
  EXPECT_GT(r.stats.graph_bytes, 3u * (8 + 4) + 3u * 4);
}

}  // namespace
}  // namespace morphcheck::checker
