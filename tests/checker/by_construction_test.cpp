// Properties the exclusive world makes true by construction
// (properties/by_construction.hpp, docs/model-semantics.md): the claim is
// made exactly where the argument holds, never in the permissive world, and
// never on an instance where the search finds a violation.

#include <gtest/gtest.h>

#include "check_fixture.hpp"
#include "morphcheck/organisms/enumerate.hpp"
#include "morphcheck/properties/by_construction.hpp"

namespace morphcheck::testing {
namespace {

using checker::Verdict;
using model::Mutation;
using properties::PropertyId;

constexpr std::string_view kOccupancy = "exclusive-world occupancy";

std::string_view claim(const RunSpec& spec, PropertyId p) {
  const model::AbstractModel m(instance_for(spec));
  return properties::holds_by(m, p);
}

TEST(ByConstruction, TheExclusiveWorldClaimsDoubleDockingAndOverlapOnTheOrganisms) {
  for (const char* shape : {"organism1", "organism2"}) {
    for (const model::Strategy st : {kSingle, kMultiple}) {
      SCOPED_TRACE(std::string(shape) + " " + std::string(model::to_string(st)));
      EXPECT_EQ(claim({.shape = shape, .strategy = st}, PropertyId::NoDoubleDocking), kOccupancy);
      EXPECT_EQ(claim({.shape = shape, .strategy = st}, PropertyId::NoOverlap), kOccupancy);
      for (const PropertyId p : {PropertyId::NoDoubleDocking, PropertyId::NoOverlap}) {
        EXPECT_EQ(claim({.shape = shape, .strategy = st, .world = kPermissive}, p), "");
      }
      for (const PropertyId p : {PropertyId::LockOnSender, PropertyId::ShapeCorrect, PropertyId::BeaconDiscipline,
                                 PropertyId::NoDeadlock}) {
        EXPECT_EQ(claim({.shape = shape, .strategy = st}, p), "");
      }
    }
  }
}

TEST(ByConstruction, ALitFilledFaceWithdrawsTheClaimAndTheSearchFindsTheViolation) {
  // beacon-stays-on leaves a filled face's beacon on: a competitor that was
  // aligning when the lock closed docks into the filled face.
  const RunSpec spec{.shape = "B0", .mutation = Mutation::BeaconStaysOn, .free_robots = 2};
  EXPECT_EQ(claim(spec, PropertyId::NoDoubleDocking), "");
  EXPECT_EQ(claim(spec, PropertyId::NoOverlap), "");
  const CheckRun run = run_check(spec);
  EXPECT_EQ(run.verdict(PropertyId::NoDoubleDocking), Verdict::Violated);
  EXPECT_EQ(run.verdict(PropertyId::NoOverlap), Verdict::Violated);
}

TEST(ByConstruction, AShapeWhoseDockingWallsASiteInIsNotClaimedAndOverlaps) {
  // Every embeddable shape of up to 6 robots is claimed; BBBLBL000000LR00
  // (9 robots, the first the enumeration meets that is not) has robot 8's
  // approach cell walled in once robot 6 docks: a robot aligning there when
  // that happens starts docking into a site that is no longer open.
  for (std::size_t robots = 2; robots <= 6; ++robots) {
    for (const std::string& shape : organisms::all_sequences(robots)) {
      const model::AbstractModel m(instance_for({.shape = shape}));
      if (m.layout().embeddable()) {
        EXPECT_EQ(properties::holds_by(m, PropertyId::NoOverlap), kOccupancy) << shape;
      }
    }
  }
  const RunSpec walled{.shape = "BBBLBL000000LR00", .free_robots = 2, .properties = properties::bit(PropertyId::NoOverlap),
                       .jostling = false};
  EXPECT_EQ(claim(walled, PropertyId::NoOverlap), "");
  EXPECT_EQ(claim(walled, PropertyId::NoDoubleDocking), kOccupancy);
  const CheckRun run = run_check(walled);
  ASSERT_EQ(run.verdict(PropertyId::NoOverlap), Verdict::Violated);
  EXPECT_EQ(run.outcome(PropertyId::NoOverlap).trace->length(), 44u);
}

TEST(ByConstruction, EveryClaimIsBorneOutBySearchOnSmallShapes) {
  // Every shape of 2 to 4 robots, both strategies, K = 2 with the planted
  // bugs that change which faces open and when: wherever the claim is made,
  // the search finds the property holding.
  int claimed = 0;
  for (std::size_t robots = 2; robots <= 4; ++robots) {
    for (const std::string& shape : organisms::all_sequences(robots)) {
      for (const model::Strategy st : {kSingle, kMultiple}) {
        for (const Mutation m : {Mutation::None, Mutation::LockOnInRange, Mutation::MissingTurnGuard, Mutation::WrongBranch}) {
          const RunSpec spec{.shape = shape, .strategy = st, .mutation = m, .free_robots = 2,
                             .properties = properties::bit(PropertyId::NoDoubleDocking) | properties::bit(PropertyId::NoOverlap)};
          if (claim(spec, PropertyId::NoDoubleDocking).empty() && claim(spec, PropertyId::NoOverlap).empty()) continue;
          const CheckRun run = run_check(spec);
          for (const PropertyId p : {PropertyId::NoDoubleDocking, PropertyId::NoOverlap}) {
            if (claim(spec, p).empty()) continue;
            ++claimed;
            EXPECT_EQ(run.verdict(p), Verdict::Holds) << shape << " " << model::to_string(st) << " " << model::to_string(m);
          }
        }
      }
    }
  }
  EXPECT_GT(claimed, 0);
}

}  // namespace
}  // namespace morphcheck::testing
