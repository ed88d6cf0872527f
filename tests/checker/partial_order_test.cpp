// The partial-order reduction (docs/checker.md, "Partial-order reduction"):
// on every pinned instance the reduced search gives the full search's
// verdict for every safety property, each reduced counterexample is a run
// of the full model (verify_trace replays it step by step), violations that
// need two sites interleaved are still found, and the reduced state counts
// are pinned.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "check_fixture.hpp"
#include "morphcheck/model/label.hpp"
#include "trace_check.hpp"

namespace morphcheck::testing {
namespace {

using checker::Verdict;
using properties::PropertyId;

std::string describe(const RunSpec& s) {
  return s.shape + (s.strategy == kSingle ? " single" : " multiple") +
         (s.variant == model::Variant::Paper ? " paper" : " hardened") + " K=" + std::to_string(s.free_robots) +
         " faults=" + s.faults + (s.world == kExclusive ? " exclusive" : " permissive") +
         (s.mutation == model::Mutation::None ? "" : " mutant " + std::string(model::to_string(s.mutation)));
}

/// Every counterexample of a reduced run is a run of the full model that
/// ends in its violation, as `morphcheck trace` checks it.
void expect_traces_verify(const CheckRun& run, const std::string& shape) {
  testing::expect_traces_verify(*run.system, run.result, shape);
}

struct Comparison {
  std::uint64_t full_states = 0;
  std::uint64_t reduced_states = 0;
  std::uint64_t reduced_expansions = 0;
};

/// Runs the instance with and without the reduction and compares.
Comparison compare(RunSpec spec) {
  SCOPED_TRACE(describe(spec));
  spec.reduction = false;
  const CheckRun full = run_check(spec);
  spec.reduction = true;
  const CheckRun reduced = run_check(spec);
  // A search that stops early (every property violated, or a run the model
  // does not represent) may stop at another level with the reduction.
  if (full.result.exhausted) {
    EXPECT_TRUE(reduced.result.exhausted);
  }
  EXPECT_EQ(full.result.outcomes.size(), reduced.result.outcomes.size());
  for (std::size_t i = 0; i < full.result.outcomes.size() && i < reduced.result.outcomes.size(); ++i) {
    EXPECT_EQ(full.result.outcomes[i].verdict, reduced.result.outcomes[i].verdict)
        << properties::info(static_cast<PropertyId>(full.result.outcomes[i].property)).name;
  }
  EXPECT_LE(reduced.result.stats.states, full.result.stats.states);
  if (reduced.result.exhausted) {
    EXPECT_EQ(reduced.result.stats.reduced_expansions + reduced.result.stats.full_expansions, reduced.result.stats.states);
  }
  // Every counterexample of either search verifies as a trace of the full
  // model. (Two trace-tool bugs once failed both alike: hardened bus-loss's
  // lost copy of MSG-OrganismInfo, and a last step that violates no-overlap
  // both as a step and in its state; fixed, tests/reports/trace_verify_test.cpp.)
  expect_traces_verify(full, spec.shape);
  expect_traces_verify(reduced, spec.shape);
  return {full.result.stats.states, reduced.result.stats.states, reduced.result.stats.reduced_expansions};
}

TEST(PartialOrder, SameVerdictsAsTheFullSearchOnEveryPinnedInstance) {
  const std::vector<std::string> faults = {"none", "ir-loss", "bus-loss", "stall", "dock-fail", "crosstalk", "death"};
  std::uint64_t full = 0;
  std::uint64_t reduced = 0;
  int instances = 0;
  for (const char* shape : {"B0", "BB00", "BL00", "BB00L0", "BBLL0000L0", "RBRR0000"}) {
    for (model::Strategy strategy : {kSingle, kMultiple}) {
      for (model::Variant variant : {model::Variant::Paper, model::Variant::Hardened}) {
        for (model::WorldKind world : {kExclusive, kPermissive}) {
          for (const std::string& f : faults) {
            for (int k : {1, 2}) {
              const Comparison c = compare({.shape = shape, .strategy = strategy, .variant = variant, .free_robots = k,
                                            .faults = f, .world = world});
              full += c.full_states;
              reduced += c.reduced_states;
              ++instances;
            }
          }
        }
      }
    }
  }
  // Golden: the sums over the 672 instances (554,488 and 554,084 without the stuck-docking give-up).
  EXPECT_EQ(instances, 672);
  EXPECT_EQ(full, 657679u);
  EXPECT_EQ(reduced, 657116u);
}

TEST(PartialOrder, SameVerdictsOnTheOrganisms) {
  // K = 1 for every strategy, variant, world and fault (multiple entries:
  // without stall, bus-loss and death, which take it to millions of states);
  // K = 2 for single entry (multiple entries at K = 2 are millions of
  // states too; docs/performance.md has their figures).
  std::uint64_t full = 0;
  std::uint64_t reduced = 0;
  for (const char* shape : {"organism1", "organism2"}) {
    for (model::Strategy strategy : {kSingle, kMultiple}) {
      for (model::Variant variant : {model::Variant::Paper, model::Variant::Hardened}) {
        for (model::WorldKind world : {kExclusive, kPermissive}) {
          for (const char* f : {"none", "ir-loss", "bus-loss", "stall", "dock-fail", "crosstalk", "death"}) {
            // Multiple entries with stall, bus-loss or death: up to millions of states.
            if (strategy == kMultiple && (f == std::string("stall") || f == std::string("bus-loss") || f == std::string("death"))) continue;
            const Comparison c = compare({.shape = shape, .strategy = strategy, .variant = variant, .free_robots = 1,
                                          .faults = f, .world = world});
            full += c.full_states;
            reduced += c.reduced_states;
          }
          if (strategy == kSingle) {
            const Comparison c = compare({.shape = shape, .strategy = strategy, .variant = variant, .free_robots = 2, .world = world});
            full += c.full_states;
            reduced += c.reduced_states;
          }
        }
      }
    }
  }
  // Golden sums (the next test says why so few states are saved); 694,493
  // without the stuck-docking give-up, with which a lost or failed
  // MSG-DockingReady no longer ends the run.
  EXPECT_EQ(full, 1867510u);
  EXPECT_EQ(reduced, 1867510u);
}

TEST(PartialOrder, ReducedStateCountsArePinned) {
  // With one free robot nothing interleaves but faces nobody heads for, and
  // a cluster qualifies only while none of its faces broadcasts into an open
  // site (condition (b)): in these instances almost every state has a face
  // that broadcasts where a robot is already busy, or a lock or a new
  // arrival enabled, so the reduction saves few states. Pinned so that a
  // change to the conditions shows here.
  struct Golden {
    RunSpec spec;
    std::uint64_t full;
    std::uint64_t reduced;
  };
  const Golden goldens[] = {
      {{.shape = "organism2", .strategy = kSingle, .free_robots = 2}, 6900, 6900},
      {{.shape = "organism1", .strategy = kSingle, .free_robots = 2}, 3633, 3633},
      {{.shape = "BL00", .free_robots = 2}, 120, 120},
      // The knock-out of the fault `jostle` gives the reduction a few states to save.
      {{.shape = "organism2", .strategy = kSingle, .free_robots = 2, .faults = "jostle"}, 17511, 17498},
      {{.shape = "organism1", .strategy = kSingle, .free_robots = 2, .faults = "jostle"}, 7477, 7473},
      {{.shape = "BL00", .free_robots = 2, .faults = "jostle"}, 218, 218},
  };
  for (const Golden& g : goldens) {
    const Comparison c = compare(g.spec);
    EXPECT_EQ(c.full_states, g.full) << describe(g.spec);
    EXPECT_EQ(c.reduced_states, g.reduced) << describe(g.spec);
  }
}

TEST(PartialOrder, EveryPlantedBugIsStillCaught) {
  // compare() pins the reduced verdicts to the full ones; here each bug must
  // also show as a violation of the reduced search somewhere.
  for (model::Mutation mutant : {model::Mutation::BeaconStaysOn, model::Mutation::WrongBranch, model::Mutation::IdOffByOne,
                                 model::Mutation::MissingTurnGuard, model::Mutation::LockOnInRange}) {
    int caught = 0;
    for (model::Strategy strategy : {kSingle, kMultiple}) {
      for (int k : {1, 2}) {
        if (k == 2 && strategy == kMultiple) continue;  // 835,803 states: too slow for this suite
        const RunSpec spec{.shape = "organism2", .strategy = strategy, .mutation = mutant, .free_robots = k,
                           .world = kPermissive};
        compare(spec);
        RunSpec reduced = spec;
        reduced.reduction = true;
        const CheckRun run = run_check(reduced);
        caught += std::any_of(run.result.outcomes.begin(), run.result.outcomes.end(),
                              [](const auto& o) { return o.verdict == Verdict::Violated; });
      }
    }
    EXPECT_GT(caught, 0) << model::to_string(mutant);
  }
}

TEST(PartialOrder, ALockAtOneSiteWhileARobotAlignsAtAnotherIsStillFound) {
  // BBLL0000L0, multiple entries, permissive world: robot 5 docks on the
  // seed's left face while robot 4 aligns at robot 3's left face, whose
  // approach cell that lock takes; robot 4 then docks into a closed site.
  // The two sites are different clusters, so only condition (e) (a lock
  // elsewhere may close a cluster's site) keeps the reduction from choosing
  // robot 4's steps first and never meeting that interleaving.
  const RunSpec spec{.shape = "BBLL0000L0", .strategy = kMultiple, .free_robots = 2,
                     .properties = properties::bit(PropertyId::NoOverlap), .world = kPermissive, .reduction = true};
  const CheckRun run = run_check(spec);
  const auto& o = run.outcome(PropertyId::NoOverlap);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  ASSERT_TRUE(o.trace);
  EXPECT_TRUE(o.trace->ends_with_violating_step);
  EXPECT_EQ(model::Label::unpack(o.trace->labels.back()).kind, model::StepKind::Align);
  expect_traces_verify(run, spec.shape);
}

}  // namespace
}  // namespace morphcheck::testing
