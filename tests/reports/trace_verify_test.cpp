// verify_trace on the counterexamples the engines find, built and written
// as `check --trace` writes them and read back: each verifies. Edited
// copies are refused, with the step and what differs named. The command
// line side is tests/cli/trace_verify_cli_test.cpp.

#include <gtest/gtest.h>

#include <string>

#include "check_fixture.hpp"
#include "morphcheck/checker/liveness.hpp"
#include "morphcheck/reports/liveness_report.hpp"
#include "morphcheck/reports/trace.hpp"
#include "morphcheck/reports/trace_builder.hpp"
#include "morphcheck/reports/trace_verify.hpp"

namespace morphcheck::testing {
namespace {

using properties::PropertyId;

/// The trace as a file holds it: written to JSON and read back.
reports::Trace through_json(const reports::Trace& t) {
  return reports::trace_from_json(reports::trace_to_json(t), "t.json");
}

/// Every safety counterexample of the run verifies; returns how many.
int expect_all_verify(const CheckRun& run, const std::string& shape) {
  int n = 0;
  for (const auto& o : run.result.outcomes) {
    if (o.verdict != checker::Verdict::Violated || !o.trace) continue;
    const auto p = static_cast<PropertyId>(o.property);
    SCOPED_TRACE(std::string(properties::info(p).name));
    const reports::Trace t = through_json(reports::build_trace(*run.system, *o.trace, p, shape));
    const reports::TraceVerification v = reports::verify_trace(t, "t.json");
    EXPECT_TRUE(v.complete) << v.summary;
    EXPECT_TRUE(v.summary.starts_with("verified: ")) << v.summary;
    ++n;
  }
  return n;
}

constexpr auto kOff = model::DockingGiveUp::Off;  // the paper's FSM: a lost MSG-DockingReady deadlocks

TEST(TraceVerify, EverySafetyCounterexampleOfPinnedInstancesVerifies) {
  struct Case {
    const char* name;
    RunSpec spec;
    int violated;  // properties with a counterexample (pinned: the test must see them)
  };
  const Case cases[] = {
      {"organism2 K=2 permissive, multiple, jostle",
       {.shape = "organism2", .free_robots = 2, .faults = "jostle", .world = kPermissive}, 3},
      {"organism2 K=2 permissive, single, jostle",
       {.shape = "organism2", .strategy = kSingle, .free_robots = 2, .faults = "jostle", .world = kPermissive}, 3},
      {"organism1 K=2 exclusive, jostle", {.shape = "organism1", .free_robots = 2, .faults = "jostle"}, 2},
      {"organism2 K=2 permissive, single", {.shape = "organism2", .strategy = kSingle, .free_robots = 2, .world = kPermissive}, 1},
      {"B0 ir-loss (deadlock without the give-up)", {.shape = "B0", .faults = "ir-loss", .docking_give_up = kOff}, 1},
      {"organism2 beacon-stays-on", {.shape = "organism2", .mutation = model::Mutation::BeaconStaysOn}, 1},
      {"organism2 wrong-branch", {.shape = "organism2", .mutation = model::Mutation::WrongBranch}, 2},
      {"organism2 single, id-off-by-one", {.shape = "organism2", .strategy = kSingle, .mutation = model::Mutation::IdOffByOne}, 2},
      {"BL00 K=2 stall, stalled robots leave their cell",
       {.shape = "BL00", .free_robots = 2, .faults = "stall", .stalled_keep_cell = false}, 2},
      // A lost copy of MSG-OrganismInfo is the newcomer's step (a node), not a
      // free robot's: the verifier once looked its node up among the free robots.
      // no-overlap's last step starts docking into a closed face and ends with
      // a free robot in an organism robot's cell: the trace names the step.
      {"organism2 single beacon-stays-on K=2 ir-loss",
       {.shape = "organism2", .strategy = kSingle, .mutation = model::Mutation::BeaconStaysOn, .free_robots = 2,
        .faults = "ir-loss", .docking_give_up = kOff}, 4},
      // Planted bugs of docs/checker.md: a child handed another node's
      // count (shape-correct at run time), docking into a filled face, a
      // recruiter deaf while paused.
      {"organism2 single missing-turn-guard", {.shape = "organism2", .strategy = kSingle, .mutation = model::Mutation::MissingTurnGuard}, 2},
      {"B0 beacon-stays-on K=2", {.shape = "B0", .mutation = model::Mutation::BeaconStaysOn, .free_robots = 2}, 3},
      {"B0 deaf-while-paused", {.shape = "B0", .mutation = model::Mutation::DeafWhilePaused, .docking_give_up = kOff}, 1},
      {"RBRR0000 single hardened bus-loss",
       {.shape = "RBRR0000", .strategy = kSingle, .variant = model::Variant::Hardened, .faults = "bus-loss"}, 2},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const CheckRun run = run_check(c.spec);
    EXPECT_EQ(expect_all_verify(run, c.spec.shape), c.violated);
  }
}

TEST(TraceVerify, LivenessCounterexamplesVerify) {
  struct Case {
    const char* name;
    RunSpec spec;
    checker::Fairness fairness;
  };
  const Case cases[] = {
      {"B0 lost docking-ready", {.shape = "B0", .faults = "ir-loss:docking-ready", .docking_give_up = kOff},
       checker::Fairness::Weak},
      // With the give-up: a lasso that gives up and tries again, for ever.
      {"B0 lost docking-ready, give-up", {.shape = "B0", .faults = "ir-loss:docking-ready"}, checker::Fairness::Weak},
      {"BL00 hardened K=2 (stalls for ever)", {.shape = "BL00", .variant = model::Variant::Hardened, .free_robots = 2},
       checker::Fairness::Weak},
      {"B0 K=2 no fairness", {.shape = "B0", .free_robots = 2, .jostling = false}, checker::Fairness::None},
      {"B0 K=2 deaf-while-paused",
       {.shape = "B0", .mutation = model::Mutation::DeafWhilePaused, .free_robots = 2, .docking_give_up = kOff},
       checker::Fairness::Weak},
      {"B0 beacon-off-on-pause", {.shape = "B0", .mutation = model::Mutation::BeaconOffOnPause}, checker::Fairness::Weak},
  };
  int lassos = 0;
  int paths = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    // The safety search is not wanted, only the model: one state of it.
    CheckRun run = run_check({.shape = c.spec.shape, .variant = c.spec.variant, .mutation = c.spec.mutation,
                              .free_robots = c.spec.free_robots, .faults = c.spec.faults, .max_states = 1,
                              .jostling = c.spec.jostling, .docking_give_up = c.spec.docking_give_up});
    checker::LivenessDef what;
    what.fairness = c.fairness;
    const checker::LivenessResult r = checker::check_liveness(*run.system, checker::CheckDef{}, what);
    for (const checker::LivenessOutcome& o : r.outcomes) {
      if (o.verdict != checker::Verdict::Violated || !o.trace) continue;
      SCOPED_TRACE(o.property);
      const reports::Trace t = through_json(reports::build_liveness_trace(*run.system, o, c.spec.shape));
      (t.loop_start ? lassos : paths) += 1;
      const reports::TraceVerification v = reports::verify_trace(t, "t.json");
      EXPECT_TRUE(v.complete) << v.summary;
      EXPECT_TRUE(v.summary.starts_with("verified: ")) << v.summary;
    }
  }
  EXPECT_GE(lassos, 3);
  EXPECT_GE(paths, 3);
}

TEST(TraceVerify, AValidTraceIsNeverRefusedForWantOfCandidateRuns) {
  // Two robots in one local state are interchangeable, so several runs may
  // read alike; with room for one candidate run at a time the verifier may
  // only say "unverified: limit", never that a valid trace is wrong.
  const CheckRun run = run_check({.shape = "organism2", .free_robots = 2, .faults = "jostle", .world = kPermissive});
  reports::TraceVerifyLimits one;
  one.max_runs = 1;
  int checked = 0;
  for (const auto& o : run.result.outcomes) {
    if (o.verdict != checker::Verdict::Violated || !o.trace) continue;
    const auto p = static_cast<PropertyId>(o.property);
    const reports::Trace t = through_json(reports::build_trace(*run.system, *o.trace, p, "organism2"));
    const reports::TraceVerification v = reports::verify_trace(t, "t.json", one);
    EXPECT_TRUE(v.summary.starts_with(v.complete ? "verified: " : "unverified: limit: ")) << v.summary;
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

/// The B0 deadlock under IR loss, as a file holds it.
reports::Trace deadlock_trace() {
  const CheckRun run = run_check({.shape = "B0", .faults = "ir-loss", .docking_give_up = kOff});
  const auto& o = run.outcome(PropertyId::NoDeadlock);
  return through_json(reports::build_trace(*run.system, *o.trace, PropertyId::NoDeadlock, "B0"));
}

std::string refusal(const reports::Trace& t) {
  try {
    const reports::TraceVerification v = reports::verify_trace(t, "t.json");
    return "accepted: " + v.summary;
  } catch (const reports::TraceMismatchError& e) {
    return e.what();
  }
}

TEST(TraceVerify, ALassoMustBeAsFairAsItsSentenceSays) {
  // Two robots taking turns at B0 for ever: a cycle without fairness. Weak
  // fairness rules every such cycle out (LivenessProtocol tests), so the
  // same cycle claimed weakly fair is refused, and the class it starves named.
  CheckRun run = run_check({.shape = "B0", .free_robots = 2, .max_states = 1, .jostling = false});
  checker::LivenessDef what;
  what.fairness = checker::Fairness::None;
  const checker::LivenessResult r = checker::check_liveness(*run.system, checker::CheckDef{}, what);
  const checker::LivenessOutcome* lasso = nullptr;
  for (const auto& o : r.outcomes) if (o.property == checker::kEventuallyAssembled) lasso = &o;
  ASSERT_TRUE(lasso && lasso->trace && lasso->trace->loop_start);
  reports::Trace t = through_json(reports::build_liveness_trace(*run.system, *lasso, "B0"));
  EXPECT_TRUE(reports::verify_trace(t, "t.json").summary.ends_with("a cycle that never finishes the shape"));
  t.violation += ", and every step class enabled all along it is taken on it (weakly fair)";
  EXPECT_TRUE(refusal(t).starts_with("t.json: error: /violation: the cycle from step " + std::to_string(*t.loop_start) +
                                     " is not weakly fair as the trace says: a step of "))
      << refusal(t);
}

TEST(TraceVerify, AnEditedStateNamesTheStepAndBothStates) {
  reports::Trace t = deadlock_trace();
  ASSERT_GE(t.steps.size(), 3u);
  const std::string was = t.steps[2].after;
  t.steps[2].after = "Docking";
  ASSERT_NE(was, "Docking");
  EXPECT_EQ(refusal(t), "t.json: error: /steps/2: step 2 is not a transition of the model from the state step 1 left: "
                        "robot " + t.steps[2].robot + "'s state after: expected \"" + was + "\", found \"Docking\"");
}

TEST(TraceVerify, ARemovedStepIsFoundAtTheStepThatNoLongerFollows) {
  reports::Trace t = deadlock_trace();
  ASSERT_GE(t.steps.size(), 3u);
  t.steps.erase(t.steps.begin() + 1);
  for (std::size_t i = 0; i < t.steps.size(); ++i) t.steps[i].index = static_cast<int>(i);
  EXPECT_TRUE(refusal(t).starts_with("t.json: error: /steps/1: step 1 is not a transition of the model from the state "
                                     "step 0 left: "))
      << refusal(t);
}

TEST(TraceVerify, AShortenedTraceDoesNotEndInADeadlock) {
  reports::Trace t = deadlock_trace();
  t.steps.pop_back();
  EXPECT_TRUE(refusal(t).starts_with("t.json: error: /configuration/property: the trace does not end in a violation "
                                     "of \"no-deadlock\": the last state does not violate no-deadlock: "))
      << refusal(t);
}

TEST(TraceVerify, AnotherPropertyOrReasonIsRefused) {
  reports::Trace t = deadlock_trace();
  t.config.property = "no-double-docking";
  EXPECT_EQ(refusal(t), "t.json: error: /configuration/property: the trace does not end in a violation of "
                        "\"no-double-docking\": neither the last state nor the last step violates no-double-docking");
  reports::Trace r = deadlock_trace();
  const std::string was = r.violation;
  r.violation = "it exploded";
  EXPECT_EQ(refusal(r), "t.json: error: /violation: the reason: expected \"" + was + "\", found \"it exploded\"");
}

}  // namespace
}  // namespace morphcheck::testing
