// The search evaluates shape-correct and beacon-discipline from per-site
// tables of the site codes (properties/src/evaluate.cpp); a trace explains
// them by the rules as written. Both must agree in every reachable state,
// on instances where each property holds and on mutants that break it.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "check_fixture.hpp"
#include "model_steps.hpp"

namespace morphcheck::testing {
namespace {

using model::Mutation;
using properties::PropertyId;

struct Count {
  std::size_t states = 0;
  std::size_t shape_errors = 0;
  std::size_t beacon_errors = 0;
  std::size_t beyond_the_model = 0;  // states whose successors the model refuses (a mutant's runs)
};

// Every reachable state of the instance, each compared once.
Count compare_everywhere(const RunSpec& spec) {
  const model::AbstractModel model(instance_for(spec));
  const checker::ProtocolSystem system(model);
  const properties::Evaluator& eval = system.evaluator();
  Count n;
  model::Decoded d;
  // A mutant can lead where the abstract model stops (the search then ends
  // incomplete); such a state is still compared.
  n.beyond_the_model = checker::test::for_each_reachable(system, [&](const std::vector<std::uint64_t>& state) {
    ++n.states;
    model.decode(state.data(), d);
    const std::uint64_t open = model.open_sites(d);
    const checker::PropertyMask by_table = eval.state_violations(d, open);
    for (PropertyId p : {PropertyId::ShapeCorrect, PropertyId::BeaconDiscipline}) {
      const bool table = (by_table & properties::bit(p)) != 0;
      const std::string why = eval.explain(p, d, open, nullptr);
      EXPECT_EQ(table, !why.empty()) << properties::info(p).name << " in state " << n.states << ": " << why;
      if (table) ++(p == PropertyId::ShapeCorrect ? n.shape_errors : n.beacon_errors);
    }
  });
  return n;
}

TEST(PropertyTables, AgreeWithTheRulesWhereBothPropertiesHold) {
  for (const RunSpec& spec : {RunSpec{.shape = "organism2", .strategy = kMultiple},
                              RunSpec{.shape = "organism2", .strategy = kSingle, .free_robots = 2},
                              RunSpec{.shape = "organism1", .strategy = kMultiple, .faults = "ir-loss"}}) {
    SCOPED_TRACE(spec.shape + " " + std::string(model::to_string(spec.strategy)) + " K = " + std::to_string(spec.free_robots));
    const Count n = compare_everywhere(spec);
    EXPECT_GT(n.states, 1000u);
    EXPECT_EQ(n.shape_errors, 0u);
    EXPECT_EQ(n.beacon_errors, 0u);
    EXPECT_EQ(n.beyond_the_model, 0u);
  }
}

TEST(PropertyTables, AgreeWithTheRulesWhereABeaconShinesAtAClosedSite) {
  // LLL000 curls into itself: robot 2's left face recruits into a cell no
  // robot can reach (the fuzz corpus's lll000 trace).
  const Count n = compare_everywhere({.shape = "LLL000", .strategy = kMultiple});
  EXPECT_GT(n.beacon_errors, 0u);
}

TEST(PropertyTables, AgreeWithTheRulesOnMutantsThatBreakThem) {
  struct Case {
    Mutation mutation;
    model::Strategy strategy;
    bool breaks_shape;
  };
  for (const Case& c : {Case{Mutation::WrongBranch, kMultiple, true}, Case{Mutation::IdOffByOne, kSingle, true},
                        Case{Mutation::BeaconStaysOn, kSingle, false}, Case{Mutation::BeaconStaysOn, kMultiple, false},
                        Case{Mutation::MissingTurnGuard, kSingle, false}}) {
    SCOPED_TRACE(std::string(model::to_string(c.mutation)) + " " + std::string(model::to_string(c.strategy)));
    const Count n = compare_everywhere({.shape = "organism2", .strategy = c.strategy, .mutation = c.mutation});
    // Each mutant reaches states that break its property: the comparison
    // above has met both answers.
    EXPECT_GT(c.breaks_shape ? n.shape_errors : n.beacon_errors, 0u);
  }
}

}  // namespace
}  // namespace morphcheck::testing
