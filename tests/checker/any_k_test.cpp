// `--free-robots any` (checker/any_k.hpp): the capped model never says holds
// where a concrete K violates, its violations are checked again at a
// concrete K, and its state counts are pinned.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "morphcheck/checker/any_k.hpp"
#include "morphcheck/checker/bfs.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/properties/property.hpp"

namespace morphcheck::checker {
namespace {

model::Instance instance(const std::string& sequence, model::Variant variant, const std::string& faults = "none",
                         model::WorldKind world = model::WorldKind::Exclusive,
                         model::Strategy strategy = model::Strategy::MultipleEntries,
                         model::Mutation mutation = model::Mutation::None) {
  model::Instance inst;
  inst.target = organisms::parse_sequence(sequence);
  inst.protocol.strategy = strategy;
  inst.protocol.variant = variant;
  inst.protocol.mutation = mutation;
  inst.faults = model::faults_for(inst.protocol, model::parse_faults(faults));
  inst.world = world;
  return inst;
}

CheckResult concrete(model::Instance inst, int k) {
  inst.free_robots = k;
  const model::AbstractModel m(inst);
  const ProtocolSystem sys(m);
  CheckDef def;
  def.want_traces = false;
  return breadth_first_search(sys, def);
}

Verdict verdict_of(const CheckResult& r, int property) {
  for (const auto& o : r.outcomes) {
    if (o.property == property) return o.verdict;
  }
  return Verdict::Incomplete;
}

struct Case {
  std::string sequence;
  model::Variant variant;
  std::string faults;
  model::WorldKind world;
  model::Strategy strategy;
  model::Mutation mutation = model::Mutation::None;
};

// A sample of shapes, faults, worlds and mutants, small enough that K = 3
// and the capped model are explored in well under a second each.
const std::vector<Case> kSample = {
    {"B0", model::Variant::Paper, "none", model::WorldKind::Exclusive, model::Strategy::MultipleEntries},
    {"B0", model::Variant::Hardened, "ir-loss", model::WorldKind::Exclusive, model::Strategy::MultipleEntries},
    {"B0", model::Variant::Paper, "stall", model::WorldKind::Exclusive, model::Strategy::SingleEntry},
    {"B0", model::Variant::Paper, "death", model::WorldKind::Exclusive, model::Strategy::MultipleEntries},
    {"B0", model::Variant::Hardened, "none", model::WorldKind::Permissive, model::Strategy::MultipleEntries},
    {"BB00", model::Variant::Paper, "none", model::WorldKind::Permissive, model::Strategy::SingleEntry},
    {"BB00", model::Variant::Hardened, "none", model::WorldKind::Exclusive, model::Strategy::SingleEntry},
    {"BB00", model::Variant::Paper, "none", model::WorldKind::Exclusive, model::Strategy::MultipleEntries,
     model::Mutation::BeaconStaysOn},
};

TEST(AnyK, NeverHoldsWhereAConcreteKViolates) {
  for (const Case& c : kSample) {
    SCOPED_TRACE(c.sequence + " " + std::string(model::to_string(c.variant)) + " " + c.faults + " " +
                 std::string(model::to_string(c.world)) + " " + std::string(model::to_string(c.strategy)));
    const model::Instance base = instance(c.sequence, c.variant, c.faults, c.world, c.strategy, c.mutation);
    CheckDef def;
    const AnyKResult any = check_any_k(base, def, AnyKDef{2, 3});
    EXPECT_EQ(any.cap, 2);
    EXPECT_EQ(any.max_k, 3);
    ASSERT_TRUE(any.capped.exhausted);
    std::vector<CheckResult> ks;
    for (int k = 1; k <= 3; ++k) ks.push_back(concrete(base, k));
    for (const AnyKOutcome& o : any.outcomes) {
      bool some_k_violates = false;
      for (const CheckResult& r : ks) some_k_violates = some_k_violates || verdict_of(r, o.property) == Verdict::Violated;
      if (some_k_violates) {
        EXPECT_NE(o.verdict, AnyKVerdict::Holds) << "property " << o.property;
        // The capped model covers K >= 2; K = 1 is checked exactly.
        if (verdict_of(ks[1], o.property) == Verdict::Violated || verdict_of(ks[2], o.property) == Verdict::Violated) {
          EXPECT_EQ(o.capped, Verdict::Violated) << "property " << o.property;
        }
      }
      if (o.verdict == AnyKVerdict::Violated) {
        ASSERT_NE(o.witness, nullptr);
        EXPECT_EQ(o.witness->k, o.k);
        EXPECT_EQ(verdict_of(ks[static_cast<std::size_t>(o.k - 1)], o.property), Verdict::Violated);
        // The smallest K that shows it.
        for (int k = 1; k < o.k; ++k) EXPECT_NE(verdict_of(ks[static_cast<std::size_t>(k - 1)], o.property), Verdict::Violated);
      }
      if (o.verdict == AnyKVerdict::Holds) {
        for (const CheckResult& r : ks) EXPECT_EQ(verdict_of(r, o.property), Verdict::Holds);
      }
    }
  }
}

TEST(AnyK, AMutantIsCaughtForEveryK) {
  const model::Instance base = instance("BB00", model::Variant::Hardened, "none", model::WorldKind::Exclusive,
                                        model::Strategy::MultipleEntries, model::Mutation::BeaconStaysOn);
  const AnyKResult any = check_any_k(base, CheckDef{}, AnyKDef{});
  bool violated = false;
  for (const AnyKOutcome& o : any.outcomes) violated = violated || o.verdict == AnyKVerdict::Violated;
  EXPECT_TRUE(violated);
}

TEST(AnyK, ViolationOfTheCappedModelIsReCheckedConcretely) {
  // Paper, B0, `jostle`: a phantom lock needs two robots; K = 1 holds, so
  // the capped model's violation is shown again at K = 2 with a trace.
  const model::Instance base = instance("B0", model::Variant::Paper, "jostle");
  const AnyKResult any = check_any_k(base, CheckDef{}, AnyKDef{});
  bool seen = false;
  for (const AnyKOutcome& o : any.outcomes) {
    if (o.property != static_cast<int>(properties::PropertyId::LockOnSender)) continue;
    seen = true;
    EXPECT_EQ(o.capped, Verdict::Violated);
    EXPECT_EQ(o.verdict, AnyKVerdict::Violated);
    EXPECT_EQ(o.k, 2);
    EXPECT_EQ(o.k_tried, (std::vector<int>{1, 2}));
    ASSERT_NE(o.witness, nullptr);
    bool traced = false;
    for (const auto& po : o.witness->result.outcomes) traced = traced || (po.property == o.property && po.trace);
    EXPECT_TRUE(traced);
  }
  EXPECT_TRUE(seen);
}

TEST(AnyK, NotReproducedIsInconclusiveNeverHolds) {
  // With no concrete K at or above the cap to re-check at (max_k 1), the
  // capped model's phantom lock on B0 (`jostle`; K = 1 holds) stays inconclusive.
  const model::Instance base = instance("B0", model::Variant::Paper, "jostle");
  const AnyKResult any = check_any_k(base, CheckDef{}, AnyKDef{2, 1});
  bool seen = false;
  for (const AnyKOutcome& o : any.outcomes) {
    if (o.property != static_cast<int>(properties::PropertyId::LockOnSender)) continue;
    seen = true;
    EXPECT_EQ(o.capped, Verdict::Violated);
    EXPECT_EQ(o.verdict, AnyKVerdict::Inconclusive);
    EXPECT_EQ(o.k_tried, (std::vector<int>{1}));
    EXPECT_EQ(o.witness, nullptr);
  }
  EXPECT_TRUE(seen);
}

TEST(AnyK, GoldenStateCountsOfTheCappedModel) {
  struct Golden {
    std::string sequence;
    model::Variant variant;
    const char* faults;
    int cap;
    std::uint64_t states;
    std::uint64_t transitions;
  };
  const std::vector<Golden> golden = {
      {"B0", model::Variant::Paper, "none", 2, 775, 4898},
      {"BB00", model::Variant::Paper, "none", 2, 3204, 22857},
      {"B0", model::Variant::Hardened, "none", 2, 2597, 19240},
      {"B0", model::Variant::Paper, "none", 3, 2512, 16137},
      {"B0", model::Variant::Paper, "jostle", 2, 1509, 10555},
      {"BB00", model::Variant::Paper, "jostle", 2, 6140, 47687},
      {"B0", model::Variant::Hardened, "jostle", 2, 9479, 87223},
      {"B0", model::Variant::Paper, "jostle", 3, 4912, 34899},
  };
  for (const Golden& g : golden) {
    model::Instance inst = instance(g.sequence, g.variant, g.faults);
    inst.free_cap = g.cap;
    const model::AbstractModel m(inst);
    EXPECT_EQ(m.free_cap(), g.cap);
    const ProtocolSystem sys(m);
    CheckDef def;
    def.want_traces = false;
    const CheckResult r = breadth_first_search(sys, def);
    EXPECT_TRUE(r.exhausted);
    EXPECT_EQ(r.stats.states, g.states) << g.sequence << " cap " << g.cap << " " << g.faults;
    EXPECT_EQ(r.stats.transitions, g.transitions) << g.sequence << " cap " << g.cap << " " << g.faults;
  }
}

TEST(AnyK, CapOutsideItsRangeIsRefused) {
  model::Instance inst = instance("B0", model::Variant::Paper);
  inst.free_cap = 1;
  EXPECT_THROW(model::AbstractModel{inst}, model::ModelError);
  inst.free_cap = model::kMaxFreeCap + 1;
  EXPECT_THROW(model::AbstractModel{inst}, model::ModelError);
}

}  // namespace
}  // namespace morphcheck::checker
