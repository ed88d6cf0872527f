// The engine's promises: threads change nothing, limits give incomplete
// (never holds), and every counterexample replays step by step.

#include <gtest/gtest.h>

#include "check_fixture.hpp"

namespace morphcheck::testing {
namespace {

using checker::Verdict;
using properties::PropertyId;

TEST(Engine, ThreadCountChangesNeitherStatesNorVerdictsNorTraces) {
  const RunSpec one{.shape = "organism2", .strategy = kMultiple, .free_robots = 2, .threads = 1};
  RunSpec two = one;
  two.threads = 2;
  const CheckRun a = run_check(one);
  const CheckRun b = run_check(two);
  EXPECT_EQ(a.result.stats.states, b.result.stats.states);
  EXPECT_EQ(a.result.stats.transitions, b.result.stats.transitions);
  EXPECT_EQ(a.result.stats.depth, b.result.stats.depth);
  ASSERT_EQ(a.result.outcomes.size(), b.result.outcomes.size());
  for (std::size_t i = 0; i < a.result.outcomes.size(); ++i) {
    EXPECT_EQ(a.result.outcomes[i].verdict, b.result.outcomes[i].verdict);
    ASSERT_EQ(a.result.outcomes[i].trace.has_value(), b.result.outcomes[i].trace.has_value());
    if (a.result.outcomes[i].trace) {
      EXPECT_EQ(a.result.outcomes[i].trace->labels, b.result.outcomes[i].trace->labels);
      EXPECT_EQ(a.result.outcomes[i].trace->states, b.result.outcomes[i].trace->states);
    }
  }
}

TEST(Engine, StateLimitGivesIncompleteNeverHolds) {
  const CheckRun run = run_check({.shape = "organism2", .strategy = kMultiple, .max_states = 100});
  EXPECT_FALSE(run.result.exhausted);
  EXPECT_EQ(run.result.incomplete_reason, "state limit reached");
  for (const auto& o : run.result.outcomes) EXPECT_EQ(o.verdict, Verdict::Incomplete);
}

struct FindSuccessor final : checker::SuccessorVisitor {
  const std::vector<std::uint64_t>& target;
  std::uint64_t label;
  bool found = false;
  FindSuccessor(const std::vector<std::uint64_t>& t, std::uint64_t l) : target(t), label(l) {}
  void operator()(const std::uint64_t* s, std::uint64_t l, checker::PropertyMask) override {
    if (l == label && std::equal(target.begin(), target.end(), s)) found = true;
  }
};

TEST(Engine, CounterexamplesReplayFromTheInitialState) {
  const CheckRun run = run_check({.shape = "organism2", .strategy = kSingle, .free_robots = 2, .faults = "ir-loss,jostle",
                                  .world = kPermissive});
  auto expander = run.system->make_expander();
  std::vector<std::uint64_t> init(static_cast<std::size_t>(run.system->words()));
  run.system->initial_state(init.data());
  int traces = 0;
  for (const auto& o : run.result.outcomes) {
    if (!o.trace) continue;
    ++traces;
    const auto& cx = *o.trace;
    ASSERT_EQ(cx.states.front(), init);
    ASSERT_EQ(cx.states.size(), cx.labels.size() + 1);
    EXPECT_EQ(cx.length(), o.depth + (cx.ends_with_violating_step ? 1u : 0u));
    for (std::size_t i = 0; i < cx.labels.size(); ++i) {
      FindSuccessor find(cx.states[i + 1], cx.labels[i]);
      expander->expand(cx.states[i].data(), find);
      EXPECT_TRUE(find.found) << "step " << i;
    }
  }
  EXPECT_GE(traces, 3);
}

TEST(Engine, ShortestCounterexample) {
  // No path to a deadlock shorter than the one reported exists: the search
  // is breadth-first, so the violation depth is the trace length.
  const CheckRun run = run_check({.shape = "B0", .faults = "ir-loss", .docking_give_up = model::DockingGiveUp::Off});
  const auto& o = run.outcome(PropertyId::NoDeadlock);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  EXPECT_EQ(o.trace->length(), 4u);  // open, hear, beacon (InRange lost), align (DockingReady lost)
}

}  // namespace
}  // namespace morphcheck::testing
