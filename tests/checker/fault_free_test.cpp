// Without faults and without competition (K = 1) the paper's protocol
// assembles every shape whose sites stay open; the state counts are pinned
// so that a change in the model's size is noticed.

#include <gtest/gtest.h>

#include "check_fixture.hpp"
#include "morphcheck/organisms/enumerate.hpp"
#include "morphcheck/organisms/shape_analysis.hpp"

namespace morphcheck::testing {
namespace {

using checker::Verdict;
using properties::PropertyId;

TEST(FaultFree, PaperOrganismsAssembleUnderBothStrategies) {
  for (const char* shape : {"organism1", "organism2"}) {
    for (model::Strategy s : {kSingle, kMultiple}) {
      const CheckRun run = run_check({.shape = shape, .strategy = s});
      EXPECT_TRUE(run.all_hold()) << shape << " " << model::to_string(s);
    }
  }
}

TEST(FaultFree, EveryOpenShapeUpToFiveRobotsHolds) {
  int single_checked = 0;
  int multiple_checked = 0;
  for (std::size_t n = 1; n <= 5; ++n) {
    organisms::for_each_tree(n, [&](const organisms::Tree& tree, std::string_view seq) {
      const organisms::ShapeAnalysis a = organisms::analyse_shape(tree, {.explain = false});
      const std::string sequence(seq);
      if (a.embeddable && a.single_entry_open) {
        ++single_checked;
        EXPECT_TRUE(run_check({.shape = sequence, .strategy = kSingle}).all_hold()) << "single " << sequence;
      }
      if (a.embeddable && a.multiple_entries_open) {
        ++multiple_checked;
        EXPECT_TRUE(run_check({.shape = sequence, .strategy = kMultiple}).all_hold()) << "multiple " << sequence;
      }
      return true;
    });
  }
  // As `morphcheck shapes --max-robots 5` counts them: 1 + 3 + 12 + 53 + 243.
  EXPECT_EQ(single_checked, 312);
  EXPECT_EQ(multiple_checked, 312);
}

struct Golden {
  const char* shape;
  model::Strategy strategy;
  int k;
  const char* faults;
  std::uint64_t states;
  std::uint64_t transitions;
  std::uint32_t depth;
  model::DockingGiveUp give_up = model::kDefaultDockingGiveUp;
};

TEST(FaultFree, GoldenStateCounts) {
  const Golden cases[] = {
      {"B0", kSingle, 1, "none", 12, 15, 7},
      {"B0", kMultiple, 1, "none", 12, 15, 7},
      {"organism2", kSingle, 1, "none", 371, 888, 77},
      {"organism2", kMultiple, 1, "none", 10336, 27675, 67},
      // Without bodies two robots may dock at one face, and the one whose
      // MSG-DockingReady went into the other's copy may give up: more transitions, no new state.
      {"organism2", kSingle, 2, "none", 10408, 37194, 80},
      {"organism2", kSingle, 2, "none", 10408, 34367, 80, model::DockingGiveUp::Off},
      // The first checker's model: no bodies, no give-up, and a jostle that
      // also knocked robots out of Docking (the fault `jostle` now): its counts, unchanged.
      {"organism2", kSingle, 2, "jostle", 19253, 63867, 91, model::DockingGiveUp::Off},
  };
  for (const Golden& g : cases) {
    const CheckRun run = run_check({.shape = g.shape, .strategy = g.strategy, .free_robots = g.k, .faults = g.faults,
                                    .world = kPermissive, .docking_give_up = g.give_up});
    SCOPED_TRACE(std::string(g.shape) + " " + std::string(model::to_string(g.strategy)) + " K=" + std::to_string(g.k) + " " +
                 g.faults + " give-up " + std::string(model::to_string(g.give_up)));
    EXPECT_TRUE(run.result.exhausted);
    EXPECT_EQ(run.result.stats.states, g.states);
    EXPECT_EQ(run.result.stats.transitions, g.transitions);
    EXPECT_EQ(run.result.stats.depth, g.depth);
  }
}

TEST(FaultFree, BenchmarkInstancesPackIntoOneWord) {
  // docs/model-semantics.md and docs/performance.md rely on this.
  for (model::Strategy s : {kSingle, kMultiple}) {
    model::Instance inst;
    inst.target = organisms::resolve_shape("organism2").tree;
    inst.protocol.strategy = s;
    inst.free_robots = 3;
    inst.faults = model::parse_faults("ir-loss");
    // Bodies on the grid give free robots more codes (79 for organism 2);
    // the free robots' codes are one mixed-radix number, so it still fits.
    const model::AbstractModel m(inst);
    EXPECT_EQ(m.words(), 1);
    EXPECT_EQ(m.bits_used(), 63);
  }
}

TEST(FaultFree, ExploringWithNothingToDecideVisitsTheSameStates) {
  const CheckRun run = run_check({.shape = "organism2", .strategy = kMultiple, .properties = 0});
  EXPECT_TRUE(run.result.exhausted);
  EXPECT_EQ(run.result.stats.states, 10336u);
}

}  // namespace
}  // namespace morphcheck::testing
