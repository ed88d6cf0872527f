// The sweep's one exploration for safety and liveness
// (check_safety_and_liveness) decides exactly what the two engines decide
// apart: the breadth-first engine's safety verdicts, state and transition
// counts and counterexample lengths, and the liveness engine's verdicts,
// on instances where properties hold and where they fail.

#include <gtest/gtest.h>

#include "check_fixture.hpp"
#include "model_steps.hpp"
#include "morphcheck/checker/liveness.hpp"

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
      {"B0", S::MultipleEntries, V::Paper, 2, "ir-loss"},          // lock-on-sender violated, always-assemblable too
      {"B0L0", S::SingleEntry, V::Paper, 2, "ir-loss"},
      {"BL00", S::MultipleEntries, V::Hardened, 2, "ir-loss"},     // everything holds
      {"organism1", S::MultipleEntries, V::Paper, 1, "none"},
      {"B0", S::MultipleEntries, V::Paper, 2, "ir-loss:docking-ready"},  // deadlock and a livelock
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
    if (std::string(c.faults) == "ir-loss" && c.variant == V::Paper) {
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

}  // namespace
}  // namespace morphcheck::checker
