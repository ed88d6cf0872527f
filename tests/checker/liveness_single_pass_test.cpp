// The sweep's one exploration for safety and liveness
// (check_safety_and_liveness) decides exactly what the two engines decide
// apart: the breadth-first engine's safety verdicts, state and transition
// counts and counterexample lengths, and the liveness engine's verdicts,
// on instances where properties hold and where they fail.

#include <gtest/gtest.h>

#include "check_fixture.hpp"
#include "model_steps.hpp"
#include "morphcheck/checker/liveness.hpp"
#include "morphcheck/checker/symmetry.hpp"

namespace morphcheck::checker {
namespace {

struct Case {
  const char* shape;
  model::Strategy strategy;
  model::Variant variant;
  int k;
  const char* faults;
};

TEST(LivenessSinglePass, AgreesWithTheBreadthFirstEngineAndTheLivenessEngine) {
  using S = model::Strategy;
  using V = model::Variant;
  const Case cases[] = {
      {"B0", S::MultipleEntries, V::Paper, 2, "ir-loss,jostle"},          // lock-on-sender violated, always-assemblable too
      {"B0L0", S::SingleEntry, V::Paper, 2, "ir-loss,jostle"},
      {"BL00", S::MultipleEntries, V::Hardened, 2, "ir-loss"},     // everything holds
      {"organism1", S::MultipleEntries, V::Paper, 1, "none"},
      {"B0", S::MultipleEntries, V::Paper, 2, "ir-loss:docking-ready,jostle"},  // deadlock and a livelock
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.shape) + " " + std::string(model::to_string(c.strategy)) + " k" + std::to_string(c.k) +
                 " " + c.faults);
    testing::RunSpec spec;
    spec.shape = c.shape;
    spec.strategy = c.strategy;
    spec.variant = c.variant;
    spec.free_robots = c.k;
    spec.faults = c.faults;
    const testing::CheckRun bfs = testing::run_check(spec);
    ASSERT_TRUE(bfs.result.exhausted);

    CheckDef def;
    def.properties = spec.properties;
    LivenessDef what;
    what.eventually_assembled = false;
    what.metrics = false;  // the sweep's lean graph
    const SafetyAndLiveness one = check_safety_and_liveness(*bfs.system, def, what);
    const LivenessResult two = check_liveness(*bfs.system, def, what);

    ASSERT_TRUE(one.safety.exhausted);
    EXPECT_EQ(one.safety.stats.states, bfs.result.stats.states);
    EXPECT_EQ(one.safety.stats.transitions, bfs.result.stats.transitions);
    EXPECT_EQ(one.safety.stats.depth, bfs.result.stats.depth);
    ASSERT_EQ(one.safety.outcomes.size(), bfs.result.outcomes.size());
    bool any_violated = false;
    for (std::size_t i = 0; i < one.safety.outcomes.size(); ++i) {
      const PropertyOutcome& a = one.safety.outcomes[i];
      const PropertyOutcome& b = bfs.result.outcomes[i];
      SCOPED_TRACE(properties::info(static_cast<properties::PropertyId>(a.property)).name);
      EXPECT_EQ(a.property, b.property);
      EXPECT_EQ(a.verdict, b.verdict);
      if (a.verdict != Verdict::Violated) continue;
      any_violated = true;
      EXPECT_EQ(a.depth, b.depth);
      ASSERT_TRUE(a.trace && b.trace);
      EXPECT_EQ(a.trace->length(), b.trace->length()) << "both are shortest";
      EXPECT_EQ(a.trace->ends_with_violating_step, b.trace->ends_with_violating_step);
      test::expect_transitions(*bfs.system, *a.trace);
    }
    ASSERT_EQ(one.liveness.outcomes.size(), 1u);
    ASSERT_EQ(two.outcomes.size(), 1u);
    EXPECT_EQ(one.liveness.outcomes[0].verdict, two.outcomes[0].verdict);
    EXPECT_EQ(one.liveness.stats.states, two.stats.states);
    EXPECT_EQ(one.liveness.stats.edges, two.stats.edges);
    if (two.outcomes[0].trace) {
      EXPECT_EQ(one.liveness.outcomes[0].trace->length(), two.outcomes[0].trace->length());
    }
    // The lean graph keeps 4 bytes an edge, the full one 20.
    const LivenessResult full = check_liveness(*bfs.system, def, LivenessDef{});
    EXPECT_LT(one.liveness.stats.graph_bytes, full.stats.graph_bytes);
    if (std::string(c.faults) == "ir-loss,jostle" && c.variant == V::Paper) {
      EXPECT_TRUE(any_violated);
    }
  }
}

TEST(LivenessSinglePass, ALimitLeavesEverythingUndecidedButWhatIsAlreadyViolated) {
  testing::RunSpec spec;
  spec.free_robots = 2;
  spec.faults = "ir-loss";
  const testing::CheckRun bfs = testing::run_check(spec);
  CheckDef def;
  def.max_states = 40;
  LivenessDef what;
  what.eventually_assembled = false;
  what.metrics = false;
  const SafetyAndLiveness one = check_safety_and_liveness(*bfs.system, def, what);
  EXPECT_FALSE(one.safety.exhausted);
  EXPECT_EQ(one.safety.incomplete_reason, "state limit reached");
  for (const auto& o : one.safety.outcomes) EXPECT_NE(o.verdict, Verdict::Holds);
  ASSERT_EQ(one.liveness.outcomes.size(), 1u);
  EXPECT_EQ(one.liveness.outcomes[0].verdict, Verdict::Incomplete);
}

// Without a liveness trace a dead end short of the goal decides
// always-assemblable: the search keeps no more edges, and with
// stop_when_decided it stops at the end of the level where the last
// property fell. The verdicts never change; a property that holds still
// needs every state, so no such case stops.
TEST(LivenessSinglePass, EarlyDecisionsGiveTheFullSearchsVerdicts) {
  using S = model::Strategy;
  using V = model::Variant;
  using properties::PropertyId;
  const PropertyMask deadlock_only = PropertyMask{1} << static_cast<int>(PropertyId::NoDeadlock);
  struct Early {
    Case c;
    PropertyMask properties;
    bool stops;
  };
  const Early cases[] = {
      {{"B0", S::MultipleEntries, V::Paper, 2, "ir-loss:docking-ready,jostle"}, deadlock_only, true},
      {{"B0L0", S::SingleEntry, V::Paper, 2, "ir-loss,jostle"}, deadlock_only, true},
      {{"B0L0", S::SingleEntry, V::Paper, 2, "ir-loss,jostle"}, properties::kAllSafety, false},  // some hold
      {{"BL00", S::MultipleEntries, V::Hardened, 2, "ir-loss"}, deadlock_only, false},     // everything holds
      {{"B0", S::MultipleEntries, V::Paper, 2, "ir-loss:docking-ready,jostle"}, 0, true},         // always-assemblable alone
  };
  int stopped = 0;
  int word_sets = 0;  // lean searches that moved to the one-word membership set (graph.cpp, WordSet)
  for (const Early& e : cases) {
    const Case& c = e.c;
    SCOPED_TRACE(std::string(c.shape) + " " + std::string(model::to_string(c.strategy)) + " " + c.faults +
                 " properties " + std::to_string(e.properties));
    testing::RunSpec spec;
    spec.shape = c.shape;
    spec.strategy = c.strategy;
    spec.variant = c.variant;
    spec.free_robots = c.k;
    spec.faults = c.faults;
    const testing::CheckRun bfs = testing::run_check(spec);
    CheckDef def;
    def.properties = e.properties;
    LivenessDef what;
    what.eventually_assembled = false;
    what.metrics = false;
    const SafetyAndLiveness full = check_safety_and_liveness(*bfs.system, def, what);
    what.want_traces = false;
    const SafetyAndLiveness lean = check_safety_and_liveness(*bfs.system, def, what);
    what.stop_when_decided = true;
    const SafetyAndLiveness early = check_safety_and_liveness(*bfs.system, def, what);

    ASSERT_TRUE(full.safety.exhausted);
    EXPECT_FALSE(full.stopped_when_decided);
    EXPECT_FALSE(lean.stopped_when_decided);
    // Edges dropped or not, the same states, transitions and verdicts.
    EXPECT_TRUE(lean.safety.exhausted);
    EXPECT_EQ(lean.safety.stats.states, full.safety.stats.states);
    EXPECT_EQ(lean.safety.stats.transitions, full.safety.stats.transitions);
    if (bfs.system->words() == 1 && lean.liveness.stats.edges == 0 && lean.safety.stats.transitions > 0) ++word_sets;
    EXPECT_EQ(early.stopped_when_decided, e.stops);
    stopped += early.stopped_when_decided ? 1 : 0;
    if (e.stops) {
      EXPECT_FALSE(early.safety.exhausted);
      EXPECT_LT(early.safety.stats.states, full.safety.stats.states);
    } else {
      EXPECT_TRUE(early.safety.exhausted);
      EXPECT_EQ(early.safety.stats.states, full.safety.stats.states);
    }
    for (const SafetyAndLiveness* r : {&lean, &early}) {
      ASSERT_EQ(r->safety.outcomes.size(), full.safety.outcomes.size());
      for (std::size_t i = 0; i < full.safety.outcomes.size(); ++i) {
        const PropertyOutcome& a = r->safety.outcomes[i];
        const PropertyOutcome& b = full.safety.outcomes[i];
        EXPECT_EQ(a.verdict, b.verdict);
        EXPECT_EQ(a.depth, b.depth);
        if (a.verdict != Verdict::Violated) continue;
        // The first violation in breadth-first order is met before any stop.
        ASSERT_TRUE(a.trace && b.trace);
        EXPECT_EQ(a.trace->states, b.trace->states);
        EXPECT_EQ(a.trace->labels, b.trace->labels);
      }
      ASSERT_EQ(r->liveness.outcomes.size(), 1u);
      EXPECT_EQ(r->liveness.outcomes[0].verdict, full.liveness.outcomes[0].verdict);
      EXPECT_EQ(r->liveness.outcomes[0].reason, full.liveness.outcomes[0].reason);
      EXPECT_FALSE(r->liveness.outcomes[0].trace) << "no liveness trace was asked";
    }
    if (e.stops) {
      EXPECT_EQ(full.liveness.outcomes[0].verdict, Verdict::Violated);
    }
  }
  EXPECT_EQ(stopped, 3);
  EXPECT_GT(word_sets, 0) << "the set that replaces the id table is exercised";
}

// A sweep searches a self-mirror shape under multiple entries up to its
// mirror image (LivenessDef::symmetry, docs/checker.md "Sweeps"): the
// quotient has the full search's verdicts, depths and shortest lengths,
// the orbit count Burnside's lemma gives (the breadth-first engine's
// quotient count, symmetry_reduction_test), and every lifted trace is a run
// of the full model.
TEST(LivenessSinglePass, TheMirrorQuotientKeepsEveryVerdict) {
  testing::RunSpec spec;
  spec.shape = "organism2";
  spec.free_robots = 1;
  spec.faults = "ir-loss";
  spec.docking_give_up = model::DockingGiveUp::Off;  // 249,877 states with the give-up: a smaller instance
  const testing::CheckRun bfs = testing::run_check(spec);
  std::string why;
  const auto g = mirror_symmetry(*bfs.model, why);
  ASSERT_TRUE(g) << why;
  CheckDef def;
  def.properties = spec.properties;
  LivenessDef what;
  what.eventually_assembled = false;
  what.metrics = false;
  const SafetyAndLiveness full = check_safety_and_liveness(*bfs.system, def, what);
  what.symmetry = g.get();
  const SafetyAndLiveness reduced = check_safety_and_liveness(*bfs.system, def, what);
  what.want_traces = false;
  what.stop_when_decided = true;
  const SafetyAndLiveness early = check_safety_and_liveness(*bfs.system, def, what);

  EXPECT_FALSE(full.up_to_symmetry);
  EXPECT_TRUE(reduced.up_to_symmetry);
  EXPECT_TRUE(early.up_to_symmetry);
  ASSERT_TRUE(full.safety.exhausted);
  ASSERT_TRUE(reduced.safety.exhausted);
  EXPECT_EQ(full.safety.stats.states, 13921u);
  EXPECT_EQ(reduced.safety.stats.states, 7071u);  // (13,921 + 221 fixed) / 2
  EXPECT_EQ(full.safety.stats.depth, reduced.safety.stats.depth);
  int violated = 0;
  for (const SafetyAndLiveness* r : {&reduced, &early}) {
    ASSERT_EQ(r->safety.outcomes.size(), full.safety.outcomes.size());
    for (std::size_t i = 0; i < full.safety.outcomes.size(); ++i) {
      const PropertyOutcome& a = r->safety.outcomes[i];
      const PropertyOutcome& b = full.safety.outcomes[i];
      SCOPED_TRACE(properties::info(static_cast<properties::PropertyId>(a.property)).name);
      EXPECT_EQ(a.verdict, b.verdict);
      if (a.verdict != Verdict::Violated) continue;
      EXPECT_EQ(a.depth, b.depth);
      if (r != &reduced) continue;
      ++violated;
      ASSERT_TRUE(a.trace && b.trace);
      EXPECT_EQ(a.trace->length(), b.trace->length()) << "both are shortest";
      EXPECT_EQ(a.trace->ends_with_violating_step, b.trace->ends_with_violating_step);
      test::expect_transitions(*bfs.system, *a.trace);
      EXPECT_EQ(a.trace->states.front(), b.trace->states.front()) << "a lifted trace starts at the initial state";
    }
    ASSERT_EQ(r->liveness.outcomes.size(), 1u);
    EXPECT_EQ(r->liveness.outcomes[0].verdict, full.liveness.outcomes[0].verdict);
  }
  EXPECT_GT(violated, 0);
  EXPECT_EQ(full.liveness.outcomes[0].verdict, Verdict::Violated);
  ASSERT_TRUE(reduced.liveness.outcomes[0].trace && full.liveness.outcomes[0].trace);
  EXPECT_EQ(reduced.liveness.outcomes[0].trace->length(), full.liveness.outcomes[0].trace->length());
  test::expect_transitions(*bfs.system, *reduced.liveness.outcomes[0].trace);
  // Fairness classes are not mirror-invariant, and the metrics count paths.
  what.eventually_assembled = true;
  EXPECT_THROW(check_safety_and_liveness(*bfs.system, def, what), std::invalid_argument);
}

}  // namespace
}  // namespace morphcheck::checker
