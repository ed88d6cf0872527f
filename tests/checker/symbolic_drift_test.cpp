// The drift guard of the Z3 engine (docs/z3-engine.md): on
// random reachable states of small instances, the successors the explicit
// model computes are exactly the models of the symbolic transition relation,
// and both see the same state properties violated (no-deadlock included).
// A mutated pairing (an encoding of one instance against the explicit model
// of another) must be caught.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <random>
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
  int k;
  bool jostling = true;
  model::Mutation mutation = model::Mutation::None;
  model::DockingGiveUp give_up = model::kDefaultDockingGiveUp;
};

std::string name(const Config& c) {
  return fmt::format("{} {} {} {} {} K={} mutant {} give-up {}", c.shape, model::to_string(c.strategy),
                     model::to_string(c.variant), model::to_string(c.world), c.faults, c.k, model::to_string(c.mutation),
                     model::to_string(c.give_up));
}

model::Instance instance(const Config& c) {
  model::Instance inst;
  inst.target = organisms::resolve_shape(c.shape).tree;
  inst.protocol = {c.strategy, c.variant, c.mutation};
  inst.free_robots = c.k;
  inst.faults = model::faults_for(inst.protocol, model::parse_faults(c.faults));
  inst.world = c.world;
  inst.jostling = c.jostling;
  inst.docking_give_up = c.give_up;
  return inst;
}

/// Walks `walks` random runs of up to `length` steps on `explicit_model`
/// and compares every state met with `symbolic`; returns the mismatches.
int mismatches(const model::AbstractModel& explicit_model, const SymbolicModel& symbolic, int walks, int length,
               std::uint32_t seed, std::string* first = nullptr) {
  const ProtocolSystem sys(explicit_model);
  auto ex = sys.make_expander();
  std::mt19937 rng(seed);
  std::set<SymbolicState> seen;
  int bad = 0;
  for (int w = 0; w < walks; ++w) {
    std::vector<std::uint64_t> state(static_cast<std::size_t>(sys.words()));
    sys.initial_state(state.data());
    for (int step = 0; step < length; ++step) {
      const SymbolicState here = symbolic_state(explicit_model, state.data());
      struct Collect final : SuccessorVisitor {
        int words;
        std::vector<std::vector<std::uint64_t>> out;
        explicit Collect(int wd) : words(wd) {}
        void operator()(const std::uint64_t* s, std::uint64_t, PropertyMask) override { out.emplace_back(s, s + words); }
      } c(sys.words());
      const Expansion e = ex->expand(state.data(), c);
      if (seen.insert(here).second) {
        std::set<SymbolicState> expected;
        for (const auto& s : c.out) expected.insert(symbolic_state(explicit_model, s.data()));
        const std::vector<SymbolicState> got = symbolic.successors(here);
        const std::set<SymbolicState> got_set(got.begin(), got.end());
        PropertyMask explicit_bad = e.state_violations & ~properties::bit(properties::PropertyId::NoDeadlock);
        if (c.out.empty() && !e.final) explicit_bad |= properties::bit(properties::PropertyId::NoDeadlock);
        const PropertyMask symbolic_bad = symbolic.state_violations(here);
        if (got_set != expected || got.size() != got_set.size() || explicit_bad != symbolic_bad) {
          if (bad == 0 && first) {
            *first = fmt::format("walk {} step {}: explicit {} successors, z3 {}; violations explicit {:#x}, z3 {:#x}", w, step,
                                 expected.size(), got.size(), explicit_bad, symbolic_bad);
          }
          ++bad;
        }
      }
      if (c.out.empty()) break;
      state = c.out[std::uniform_int_distribution<std::size_t>(0, c.out.size() - 1)(rng)];
    }
  }
  return bad;
}

class SymbolicDrift : public ::testing::TestWithParam<Config> {};

TEST_P(SymbolicDrift, SuccessorsAreTheRelationsModels) {
  const Config& c = GetParam();
  const model::AbstractModel m(instance(c));
  const SymbolicModel z(m);
  std::string why;
  EXPECT_EQ(mismatches(m, z, 3, 25, 20261213, &why), 0) << name(c) << ": " << why;
}

using model::Strategy;
using model::Variant;
using model::WorldKind;
constexpr auto kM = Strategy::MultipleEntries;
constexpr auto kS = Strategy::SingleEntry;
constexpr auto kP = Variant::Paper;
constexpr auto kH = Variant::Hardened;
constexpr auto kX = WorldKind::Exclusive;
constexpr auto kW = WorldKind::Permissive;
constexpr auto kOff = model::DockingGiveUp::Off;
constexpr auto kAnyTime = model::DockingGiveUp::AnyTime;

INSTANTIATE_TEST_SUITE_P(
    Instances, SymbolicDrift,
    ::testing::Values(Config{"B0", kM, kP, kX, "none", 2}, Config{"B0", kM, kH, kX, "none", 2},
                      Config{"B0", kS, kP, kW, "ir-loss", 2}, Config{"B0", kS, kH, kW, "ir-loss", 3},
                      Config{"BB00", kM, kP, kX, "ir-loss", 2}, Config{"BB00", kM, kH, kX, "ir-loss", 2},
                      Config{"BB00", kS, kH, kX, "stall,dock-fail", 2}, Config{"BB00", kM, kP, kW, "death", 2},
                      Config{"BB00", kM, kH, kX, "death,bus-loss", 2}, Config{"BB0L00", kM, kP, kX, "crosstalk", 2},
                      Config{"BB0L00", kM, kH, kX, "crosstalk,ir-loss", 2}, Config{"BB0L00", kS, kP, kX, "ir-loss", 2},
                      Config{"BB0L00", kS, kH, kW, "none", 3}, Config{"BB00", kM, kP, kX, "bus-loss", 2},
                      // Planted bugs the encoding supports: a face that is deaf while
                      // paused, a beacon paused with MSG-Recruitment, and robots
                      // handed another node's count (docs/checker.md, "Planted bugs").
                      Config{"B0", kM, kP, kX, "none", 2, true, model::Mutation::DeafWhilePaused},
                      Config{"B0", kS, kP, kX, "ir-loss", 2, true, model::Mutation::BeaconOffOnPause},
                      Config{"BB0L00", kS, kP, kX, "none", 2, true, model::Mutation::MissingTurnGuard},
                      Config{"BB0L00", kS, kH, kX, "none", 2, true, model::Mutation::MissingTurnGuard},
                      Config{"B0", kM, kP, kX, "jostle", 2}, Config{"BB00", kS, kH, kX, "jostle,ir-loss", 2},
                      Config{"BL00", kM, kP, kW, "jostle", 3},
                      // The stuck-docking give-up in each form, where it fires: a lost or
                      // failed MSG-DockingReady (after delivery), any moment (any-time).
                      Config{"B0", kM, kP, kX, "ir-loss:docking-ready", 2}, Config{"BB00", kS, kP, kX, "dock-fail", 2},
                      Config{"BB00", kM, kH, kX, "dock-fail,ir-loss", 2}, Config{"BB0L00", kS, kH, kX, "stall,ir-loss", 2},
                      Config{"B0", kM, kP, kX, "none", 2, true, model::Mutation::None, kAnyTime},
                      Config{"BB0L00", kS, kH, kX, "none", 2, true, model::Mutation::None, kAnyTime},
                      Config{"BB00", kM, kP, kW, "ir-loss", 2, true, model::Mutation::None, kAnyTime},
                      Config{"BB00", kS, kP, kX, "ir-loss,dock-fail", 2, true, model::Mutation::None, kOff}));

/// Random walks of the explicit model of `explored` that the encoding of
/// `encoded`, a different instance, does not follow: a guard test's measure.
int drift_between(const Config& encoded, const Config& explored) {
  const model::AbstractModel e(instance(encoded));
  const model::AbstractModel x(instance(explored));
  const SymbolicModel z(e);
  return mismatches(x, z, 6, 30, 20261213);
}

TEST(SymbolicDriftGuard, CatchesAnEncodingWithoutTheGiveUp) {
  // The encoding of B0 with the give-up off, against the explicit model
  // with it: a robot whose MSG-DockingReady was lost gives up in one only.
  Config with{"B0", kM, kP, kX, "ir-loss:docking-ready", 1};
  Config without = with;
  without.give_up = kOff;
  EXPECT_GT(drift_between(without, with), 0);
}

TEST(SymbolicDriftGuard, CatchesAnEncodingWithoutTheKnockOut) {
  // The encoding of B0 with the fault `jostle`, against the explicit model
  // without it: a robot in Docking stalls in one and not in the other.
  Config with{"B0", kM, kP, kX, "jostle", 2};
  Config without = with;
  without.faults = "none";
  EXPECT_GT(drift_between(with, without), 0);
}

TEST(SymbolicDriftGuard, CatchesAnEncodingOfAnotherInstance) {
  // The encoding of B0 with jostling, against the explicit model without:
  // two robots at one face stall each other in one and not the other.
  Config with{"B0", kM, kP, kX, "none", 2, true};
  Config without = with;
  without.jostling = false;
  EXPECT_GT(drift_between(with, without), 0);
}

TEST(SymbolicDriftGuard, RefusesSingleEntryPaperBusLoss) {
  const model::AbstractModel m(instance(Config{"B0", kS, kP, kX, "bus-loss", 1}));
  EXPECT_THROW(SymbolicModel{m}, SymbolicUnsupported);
}

}  // namespace
}  // namespace morphcheck::checker
