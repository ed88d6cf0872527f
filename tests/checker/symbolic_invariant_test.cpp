// The domain invariant the Z3 engine's all-K proofs assume
// (checker/src/symbolic_invariant.cpp): Houdini's "site s never has code k"
// and "no robot has free code c" must hold in every state the explicit
// model reaches, at every K tried, and must rule something out.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <set>

#include "model_steps.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/checker/symbolic.hpp"
#include "morphcheck/organisms/resolve.hpp"

namespace morphcheck::checker {
namespace {

struct Config {
  std::string shape;
  model::Strategy strategy;
  model::Variant variant;
  model::WorldKind world;
  std::string faults;
};

model::Instance instance(const Config& c, int k) {
  model::Instance inst;
  inst.target = organisms::resolve_shape(c.shape).tree;
  inst.protocol = {c.strategy, c.variant, model::Mutation::None};
  inst.free_robots = k;
  inst.faults = model::faults_for(inst.protocol, model::parse_faults(c.faults));
  inst.world = c.world;
  return inst;
}

/// Every reachable state of the explicit model (small instances only).
std::vector<SymbolicState> reachable(const model::AbstractModel& m) {
  const ProtocolSystem sys(m);
  std::vector<SymbolicState> out;
  const std::size_t refused =
      test::for_each_reachable(sys, [&](const std::vector<std::uint64_t>& s) { out.push_back(symbolic_state(m, s.data())); });
  EXPECT_EQ(refused, 0u) << "the model refused to expand some states";
  return out;
}

class SymbolicInvariant : public ::testing::TestWithParam<Config> {};

TEST_P(SymbolicInvariant, HoldsInEveryReachableStateAtEveryK) {
  const Config& c = GetParam();
  const model::AbstractModel m1(instance(c, 1));
  const SymbolicModel z(m1);  // the relation does not depend on K
  ASSERT_GT(z.invariant_facts(), 0) << "not found inductive, or nothing kept";
  for (int k = 1; k <= 3; ++k) {
    const model::AbstractModel m(instance(c, k));
    const std::vector<SymbolicState> states = reachable(m);
    ASSERT_GT(states.size(), 1u);
    int outside = 0;
    for (const auto& s : states) outside += z.in_domain_invariant(s) ? 0 : 1;
    EXPECT_EQ(outside, 0) << c.shape << " K=" << k << ": " << states.size() << " states";
  }
}

TEST(SymbolicInvariantGuard, AStateBreakingAFactIsOutside) {
  // The check can fail: the initial state with two robots at once in a
  // non-Flocking code breaks "at most one robot has code c" or "no robot
  // has code c", whichever was kept for it.
  const model::AbstractModel m(instance({"B0", model::Strategy::MultipleEntries, model::Variant::Paper,
                                         model::WorldKind::Exclusive, "none"}, 1));
  const SymbolicModel z(m);
  ASSERT_GT(z.invariant_facts(), 0);
  std::vector<std::uint64_t> init(static_cast<std::size_t>(m.words()));
  const ProtocolSystem sys(m);
  sys.initial_state(init.data());
  const SymbolicState s0 = symbolic_state(m, init.data());
  EXPECT_TRUE(z.in_domain_invariant(s0));
  int outside = 0;
  for (int c = 1; c < m.free_codes(); ++c) {
    if (c == m.flocking_code()) continue;
    SymbolicState s = s0;
    s.count[static_cast<std::size_t>(c - 1)] = 2;
    outside += z.in_domain_invariant(s) ? 0 : 1;
  }
  EXPECT_GT(outside, 0);
}

TEST(SymbolicInvariantSeeds, SameInvariantWithFewerQueries) {
  // Seeding Houdini with the explicit model's reachable states drops
  // candidates before Z3 is asked, and changes nothing else: Houdini's
  // answer is the largest inductive subset of the candidates, and a
  // candidate false in a reachable state is in none. A seed that dropped
  // an invariant fact would show here as a different fact list.
  for (const Config& c : {Config{"B0", model::Strategy::MultipleEntries, model::Variant::Paper, model::WorldKind::Exclusive, "none"},
                          Config{"BB00", model::Strategy::MultipleEntries, model::Variant::Hardened, model::WorldKind::Exclusive, "ir-loss"}}) {
    const model::AbstractModel m(instance(c, 1));
    const SymbolicModel z(m);
    const InvariantSummary plain = z.invariant_with_seeds(0, 0);
    const InvariantSummary seeded = z.invariant_with_seeds(3, 100000);
    ASSERT_TRUE(plain.inductive) << c.shape;
    ASSERT_TRUE(seeded.inductive) << c.shape;
    EXPECT_EQ(plain.seeds, 0);
    EXPECT_EQ(plain.seeded_out, 0);
    EXPECT_GT(seeded.seeds, 1) << c.shape;
    EXPECT_GT(seeded.seeded_out, 0) << c.shape;
    EXPECT_EQ(seeded.facts, plain.facts) << c.shape;
    EXPECT_LT(seeded.rounds, plain.rounds) << c.shape;  // the seeds did drops Z3 would have had to find
  }
}

TEST(SymbolicInvariantSeeds, SeedsAreTheDistinctSymbolicStatesAtKOneToThree) {
  // The seeds are kept packed (per state its site codes and its robots'
  // codes) and deduplicated: their number must be that of the distinct
  // symbolic states the explicit model reaches at K = 1, 2, 3, counted here
  // the plain way. With deaths a state has K + 1 robot slots.
  for (const Config& c : {Config{"B0", model::Strategy::MultipleEntries, model::Variant::Hardened, model::WorldKind::Exclusive, "none"},
                          Config{"BB00", model::Strategy::SingleEntry, model::Variant::Paper, model::WorldKind::Exclusive, "ir-loss"},
                          Config{"B0", model::Strategy::MultipleEntries, model::Variant::Paper, model::WorldKind::Permissive, "death"}}) {
    std::set<SymbolicState> distinct;
    for (int k = 1; k <= 3; ++k) {
      for (SymbolicState& s : reachable(model::AbstractModel(instance(c, k)))) distinct.insert(std::move(s));
    }
    const model::AbstractModel m(instance(c, 1));
    const SymbolicModel z(m);
    EXPECT_EQ(z.invariant_with_seeds(3, 10'000'000).seeds, static_cast<int>(distinct.size())) << c.shape << " " << c.faults;
  }
}

using model::Strategy;
using model::Variant;
using model::WorldKind;

INSTANTIATE_TEST_SUITE_P(
    Instances, SymbolicInvariant,
    ::testing::Values(Config{"B0", Strategy::MultipleEntries, Variant::Paper, WorldKind::Exclusive, "none"},
                      Config{"B0", Strategy::SingleEntry, Variant::Hardened, WorldKind::Permissive, "ir-loss"},
                      Config{"BB00", Strategy::MultipleEntries, Variant::Hardened, WorldKind::Exclusive, "ir-loss"},
                      Config{"BB00", Strategy::MultipleEntries, Variant::Paper, WorldKind::Permissive, "death"},
                      Config{"BB00", Strategy::SingleEntry, Variant::Hardened, WorldKind::Exclusive, "stall,dock-fail"}));

}  // namespace
}  // namespace morphcheck::checker
