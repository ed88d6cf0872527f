// Strengthening from counterexamples to induction (checker/src/
// symbolic_strengthen.cpp): the Z3 engine's all-K proofs of what the Houdini
// invariant and induction relative to it leave open. A proof must be a
// proof: a property a mutant violates, or one violated at K = 2, must never
// come out `holds`, seeds or no seeds; and what it proves must hold at the K
// the explicit engine can reach.

#include <gtest/gtest.h>

#include "morphcheck/checker/bfs.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/checker/symbolic.hpp"
#include "morphcheck/organisms/resolve.hpp"

namespace morphcheck::checker {
namespace {

using properties::PropertyId;

model::Instance instance(const std::string& shape, model::Strategy st, model::Variant v, model::WorldKind w, int k,
                         model::Mutation mutation = model::Mutation::None) {
  model::Instance inst;
  inst.target = organisms::resolve_shape(shape).tree;
  inst.protocol = {st, v, mutation};
  inst.free_robots = k;
  inst.faults = model::faults_for(inst.protocol, {});
  inst.world = w;
  return inst;
}

/// B0, multiple entries, paper, exclusive world, with the fault `jostle`: a
/// competitor's knock-out gives the phantom lock (lock-on-sender) and a
/// deadlock at K = 2 in 9 steps, and nothing at K = 1.
model::Instance paper_b0_jostled() {
  model::Instance inst =
      instance("B0", model::Strategy::MultipleEntries, model::Variant::Paper, model::WorldKind::Exclusive, 1);
  inst.faults.jostle = true;
  return inst;
}

Verdict verdict(const SymbolicResult& r, PropertyId p) {
  for (const auto& o : r.result.outcomes) {
    if (o.property == static_cast<int>(p)) return o.verdict;
  }
  return Verdict::Incomplete;
}

Verdict explicit_verdict(const model::Instance& inst, PropertyId p) {
  const model::AbstractModel m(inst);
  const ProtocolSystem sys(m);
  CheckDef def;
  def.properties = properties::bit(p);
  const CheckResult r = breadth_first_search(sys, def);
  return r.outcomes.at(0).verdict;
}

TEST(SymbolicStrengthen, ProvesWhatSpacerLeftOpen) {
  // BB00, multiple entries, hardened, permissive world: no-deadlock was
  // incomplete after 120 s of Spacer (docs/z3-engine.md, "Current figures").
  // The invariant proves two properties; strengthening the four others,
  // each on the lemmas of those before it (no-deadlock alone is not
  // proved this way): no Spacer.
  const auto inst = [](int k) {
    return instance("BB00", model::Strategy::MultipleEntries, model::Variant::Hardened, model::WorldKind::Permissive, k);
  };
  const model::AbstractModel m(inst(1));
  SymbolicDef def;
  const SymbolicResult z = symbolic_check(m, def);
  ASSERT_TRUE(z.all_k);
  ASSERT_EQ(z.result.outcomes.size(), 6u);
  for (const auto& o : z.result.outcomes) EXPECT_EQ(o.verdict, Verdict::Holds) << o.property;
  EXPECT_EQ(z.z3.proved_by_invariant, 2);
  EXPECT_EQ(z.z3.proved_by_strengthening, 4);
  EXPECT_EQ(z.z3.spacer_proved + z.z3.spacer_refuted + z.z3.spacer_unknown, 0);
  EXPECT_GT(z.z3.strengthen_ctis, 0);
  EXPECT_GT(z.z3.strengthen_lemmas_kept, 0);
  // Beyond the seeds' K = 1..3: the explicit engine at K = 4 agrees.
  for (PropertyId p : {PropertyId::BeaconDiscipline, PropertyId::NoDeadlock}) {
    EXPECT_EQ(explicit_verdict(inst(4), p), Verdict::Holds) << static_cast<int>(p);
  }
}

TEST(SymbolicStrengthen, NeverProvesWhatAMutantViolates) {
  // The beacon stays on after the lock: beacon-discipline is violated at
  // K = 1 (the explicit engine), so no inductive strengthening exists.
  // Without seeds every blocking lemma is tried, reachable or not; with
  // them, the violation's states stop it at once. Either way: not holds.
  const model::Instance inst = instance("B0", model::Strategy::MultipleEntries, model::Variant::Hardened,
                                        model::WorldKind::Exclusive, 1, model::Mutation::BeaconStaysOn);
  ASSERT_EQ(explicit_verdict(inst, PropertyId::BeaconDiscipline), Verdict::Violated);
  const model::AbstractModel m(inst);
  for (std::size_t seeds : {std::size_t{0}, std::size_t{500000}}) {
    SymbolicDef def;
    def.properties = properties::bit(PropertyId::BeaconDiscipline);
    def.seed_states = seeds;
    def.time_limit_seconds = 60;
    const SymbolicResult z = symbolic_check(m, def);
    EXPECT_EQ(verdict(z, PropertyId::BeaconDiscipline), Verdict::Violated) << "seeds " << seeds;
    EXPECT_EQ(z.z3.proved_by_strengthening, 0) << "seeds " << seeds;
  }
}

TEST(SymbolicStrengthen, NeverProvesADeadlockAtKTwo) {
  // B0, multiple entries, paper, `jostle`: no-deadlock is violated at K = 2 (9 steps),
  // not at K = 1. Seeded at K = 1 only, the lemmas tried are true at K = 1
  // and some false at K = 2: Z3 must drop them, and must not prove it.
  // No time limit: the verdict does not depend on the machine's load.
  const model::Instance inst =
      paper_b0_jostled();
  const model::AbstractModel m(inst);
  SymbolicDef def;
  def.properties = properties::bit(PropertyId::NoDeadlock);
  def.seed_k = 1;
  const SymbolicResult z = symbolic_check(m, def);
  EXPECT_EQ(verdict(z, PropertyId::NoDeadlock), Verdict::Violated);
  EXPECT_EQ(z.z3.proved_by_strengthening, 0);
  EXPECT_EQ(z.trace_k, 2);
}

TEST(SymbolicUndecided, WhatSpacerLeavesUndecidedIsSearchedByBmc) {
  // B0, multiple entries, paper, `jostle`: lock-on-sender is violated at K = 2 in 9
  // steps. With Spacer given 2 ms it cannot refute it; the counterexample
  // search that follows (within the time limit) must still find the
  // violation, at its shortest length and smallest K.
  const model::AbstractModel m(
      paper_b0_jostled());
  SymbolicDef def;
  def.properties = properties::bit(PropertyId::LockOnSender);
  def.strengthen = false;
  def.quick_bmc_depth = 0;  // no search before Spacer (the next test has it)
  def.explicit_k = 0;       // nor the explicit engine's (tested below)
  def.spacer_seconds = 0.001;
  def.time_limit_seconds = 120;
  const SymbolicResult z = symbolic_check(m, def);
  ASSERT_EQ(z.z3.spacer_unknown, 1);
  EXPECT_EQ(verdict(z, PropertyId::LockOnSender), Verdict::Violated);
  EXPECT_EQ(z.z3.bmc_found, 1);
  EXPECT_EQ(z.trace_k, 2);
  ASSERT_TRUE(z.result.outcomes.at(0).trace.has_value());
  EXPECT_EQ(z.result.outcomes.at(0).trace->length(), 9u);
}

TEST(SymbolicUndecided, AShortViolationIsFoundBeforeSpacerRuns) {
  // The same violation, with the short search before Spacer (12 steps by
  // default): found there, Spacer is never asked; a search too short for
  // it (8 steps) leaves it to Spacer, which refutes it.
  const model::AbstractModel m(
      paper_b0_jostled());
  for (int depth : {12, 8}) {
    SymbolicDef def;
    def.properties = properties::bit(PropertyId::LockOnSender);
    def.strengthen = false;
    def.quick_bmc_depth = depth;
    def.explicit_k = 0;
    const SymbolicResult z = symbolic_check(m, def);
    EXPECT_EQ(verdict(z, PropertyId::LockOnSender), Verdict::Violated) << depth;
    EXPECT_EQ(z.z3.spacer_refuted + z.z3.spacer_unknown + z.z3.spacer_proved, depth == 12 ? 0 : 1) << depth;
    EXPECT_EQ(z.z3.spacer_refuted, depth == 12 ? 0 : 1) << depth;
    EXPECT_EQ(z.z3.bmc_found, depth == 12 ? 1 : 0) << depth;
    ASSERT_TRUE(z.result.outcomes.at(0).trace.has_value()) << depth;
    EXPECT_EQ(z.result.outcomes.at(0).trace->length(), 9u) << depth;
  }
}

TEST(SymbolicUndecided, TheExplicitSearchBeforeSpacerFindsWhatAShortBmcMisses) {
  // The same violation with BMC before Spacer too short for it (4 steps):
  // the explicit engine that follows finds it at K = 2 (K = 1 has none), 9
  // steps, so Spacer is never asked. Given 10 states at each K it cannot,
  // and Spacer refutes it.
  const model::AbstractModel m(
      paper_b0_jostled());
  for (std::uint64_t states : {std::uint64_t{1000000}, std::uint64_t{10}}) {
    SymbolicDef def;
    def.properties = properties::bit(PropertyId::LockOnSender);
    def.strengthen = false;
    def.quick_bmc_depth = 4;
    def.quick_explicit_states = states;
    const SymbolicResult z = symbolic_check(m, def);
    const bool found = states > 10;
    EXPECT_EQ(verdict(z, PropertyId::LockOnSender), Verdict::Violated) << states;
    EXPECT_EQ(z.z3.bmc_found, 0) << states;
    EXPECT_EQ(z.z3.explicit_found, found ? 1 : 0) << states;
    EXPECT_EQ(z.z3.explicit_k_max, found ? 2 : 1) << states;  // 10 states end the search at K = 1
    EXPECT_EQ(z.z3.explicit_k_done, found ? 1 : 0) << states;
    EXPECT_EQ(z.z3.spacer_refuted, found ? 0 : 1) << states;
    EXPECT_EQ(z.trace_k, 2) << states;
    ASSERT_TRUE(z.result.outcomes.at(0).trace.has_value()) << states;
    EXPECT_EQ(z.result.outcomes.at(0).trace->length(), 9u) << states;
  }
}

TEST(SymbolicUndecided, WhatSpacerAndBmcLeaveUndecidedIsSearchedExplicitlyLast) {
  // No search before Spacer, Spacer given 2 ms, BMC after it 4 steps: only
  // the explicit engine's last search finds the 9-step violation, and only
  // when it reaches K = 2. Without it, or at K = 1 only, the property stays
  // incomplete, never holds.
  const model::AbstractModel m(
      paper_b0_jostled());
  for (int k : {3, 1, 0}) {
    SymbolicDef def;
    def.properties = properties::bit(PropertyId::LockOnSender);
    def.strengthen = false;
    def.quick_bmc_depth = 0;
    def.quick_explicit_states = 0;
    def.spacer_seconds = 0.001;
    def.search_depth = 4;
    def.time_limit_seconds = 120;
    def.explicit_k = k;
    const SymbolicResult z = symbolic_check(m, def);
    ASSERT_EQ(z.z3.spacer_unknown, 1) << k;
    EXPECT_EQ(z.z3.bmc_found, 0) << k;
    EXPECT_EQ(z.z3.explicit_k_max, std::min(k, 2)) << k;  // K = 2 has the violation: K = 3 is not searched
    EXPECT_EQ(z.z3.explicit_k_done, std::min(k, 1)) << k;
    if (k >= 2) {
      EXPECT_EQ(verdict(z, PropertyId::LockOnSender), Verdict::Violated);
      EXPECT_EQ(z.z3.explicit_found, 1);
      EXPECT_EQ(z.trace_k, 2);
      ASSERT_TRUE(z.result.outcomes.at(0).trace.has_value());
      EXPECT_EQ(z.result.outcomes.at(0).trace->length(), 9u);
      EXPECT_EQ(z.result.incomplete_reason, "");
    } else {
      EXPECT_EQ(verdict(z, PropertyId::LockOnSender), Verdict::Incomplete) << k;
      EXPECT_EQ(z.z3.explicit_found, 0) << k;
      EXPECT_EQ(z.result.incomplete_reason, "Spacer stopped (time limit, or it gave up)") << k;
    }
  }
}

TEST(SymbolicUndecided, WhatSpacerRefutesGetsItsCounterexampleFromTheExplicitSearch) {
  // Spacer refutes lock-on-sender (no search before it); BMC after it, 4
  // steps, finds no path for the 9-step violation. The explicit engine
  // then gives it its counterexample (K = 2, 9 steps); without it the
  // verdict is still violated (Spacer's), with no trace and the reason why.
  const model::AbstractModel m(
      paper_b0_jostled());
  for (int k : {3, 0}) {
    SymbolicDef def;
    def.properties = properties::bit(PropertyId::LockOnSender);
    def.strengthen = false;
    def.quick_bmc_depth = 0;
    def.quick_explicit_states = 0;
    def.search_depth = 4;
    def.explicit_k = k;
    const SymbolicResult z = symbolic_check(m, def);
    ASSERT_EQ(z.z3.spacer_refuted, 1) << k;
    EXPECT_EQ(verdict(z, PropertyId::LockOnSender), Verdict::Violated) << k;
    EXPECT_EQ(z.result.outcomes.at(0).trace.has_value(), k > 0) << k;
    if (k > 0) {
      EXPECT_EQ(z.result.outcomes.at(0).trace->length(), 9u);
      EXPECT_EQ(z.trace_k, 2);
      EXPECT_EQ(z.z3.explicit_found, 1);
      EXPECT_EQ(z.result.incomplete_reason, "");
    } else {
      EXPECT_EQ(z.result.incomplete_reason,
                "violated for some K, but no counterexample with K <= 8 within 4 steps");
    }
  }
}

}  // namespace
}  // namespace morphcheck::checker
