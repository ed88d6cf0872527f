// Bugs planted in the protocol core on purpose: each must be caught by the
// property it breaks, while the unmutated protocol holds on the same instance.

#include <gtest/gtest.h>

#include "check_fixture.hpp"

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

TEST(Mutations, WrongBranchHandsRobotFiveItsSiblingsBranch) {
  const CheckRun run = run_check({.shape = "organism2", .strategy = kMultiple, .mutation = Mutation::WrongBranch});
  // Robot 2 hands its back child the left branch's inner part.
  const auto five = run.model->instance().target.find_by_name("5");
  ASSERT_TRUE(five);
  EXPECT_EQ(run.model->node_sequence(*five), "B0");
}

}  // namespace
}  // namespace morphcheck::testing
