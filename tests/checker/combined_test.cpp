// The combined engine (docs/z3-engine.md, "The combined engine"): the explicit
// search at K beside Z3's proof for every K. Its verdicts are the full
// search's wherever the full search finishes; what it adds is `holds` where
// the search cannot finish and Z3 proves the property for every K.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <atomic>

#include "check_fixture.hpp"
#include "morphcheck/checker/combined.hpp"

namespace morphcheck::checker {
namespace {

using properties::PropertyId;
using testing::RunSpec;

std::unique_ptr<model::AbstractModel> model_for(const RunSpec& spec) {
  return std::make_unique<model::AbstractModel>(testing::instance_for(spec));
}

CombinedResult run_combined(const RunSpec& spec) {
  const auto m = model_for(spec);
  CombinedDef def;
  def.search.properties = spec.properties;
  def.search.threads = 1;
  def.search.max_states = spec.max_states;
  return combined_check(*m, def);
}

PropertyOutcome outcome(Verdict v, PropertyId p, std::uint32_t depth = 0) {
  PropertyOutcome o;
  o.property = static_cast<int>(p);
  o.verdict = v;
  o.depth = depth;
  return o;
}

TEST(CombinedMerge, ACounterexampleAtKWinsAndAProofThatSaysOtherwiseIsADisagreement) {
  CheckResult search;
  search.outcomes = {outcome(Verdict::Violated, PropertyId::LockOnSender, 9),
                     outcome(Verdict::Violated, PropertyId::NoDeadlock, 25)};
  const auto merged = merge_verdicts(search, properties::bit(PropertyId::LockOnSender));
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_EQ(merged[0].verdict, Verdict::Violated);
  EXPECT_TRUE(merged[0].disagreement);  // Z3 proved what the search refutes at this K
  EXPECT_EQ(merged[1].verdict, Verdict::Violated);
  EXPECT_FALSE(merged[1].disagreement);
}

TEST(CombinedMerge, HoldsNeedsAFinishedSearchOrAProofForEveryK) {
  CheckResult search;
  search.outcomes = {outcome(Verdict::Incomplete, PropertyId::NoDoubleDocking),
                     outcome(Verdict::Incomplete, PropertyId::NoOverlap)};
  // Z3 proved the first only.
  const PropertyMask proved = properties::bit(PropertyId::NoDoubleDocking);
  auto merged = merge_verdicts(search, proved);
  EXPECT_EQ(merged[0].verdict, Verdict::Holds);
  EXPECT_TRUE(merged[0].proved_for_every_k);
  EXPECT_FALSE(merged[0].searched_to_the_end);
  EXPECT_EQ(merged[1].verdict, Verdict::Incomplete);
  EXPECT_FALSE(merged[1].proved_for_every_k);

  search.exhausted = true;
  for (auto& o : search.outcomes) o.verdict = Verdict::Holds;
  merged = merge_verdicts(search, proved);
  for (const auto& o : merged) {
    EXPECT_EQ(o.verdict, Verdict::Holds);
    EXPECT_TRUE(o.searched_to_the_end);
  }
}

// The search ends once every property is violated here or settled by the
// other engine, and it still checks the settled ones.
TEST(CombinedSearch, EndsOnceTheOtherEngineSettledTheRestAndStillChecksWhatItSettled) {
  const auto m = model_for({.shape = "B0", .free_robots = 2, .faults = "jostle"});
  const ProtocolSystem system(*m);
  const CheckResult full = breadth_first_search(system, CheckDef{});
  ASSERT_TRUE(full.exhausted);

  // Everything settled elsewhere, lock-on-sender too (falsely: it is
  // violated at K = 2 under `jostle`): the search still reports its counterexample.
  std::atomic<PropertyMask> settled{properties::kAllSafety};
  std::atomic<PropertyMask> found{0};
  CheckDef def;
  def.settled_elsewhere = &settled;
  def.violations_found = &found;
  const CheckResult r = breadth_first_search(system, def);
  EXPECT_FALSE(r.exhausted);
  EXPECT_TRUE(r.incomplete_reason.empty()) << r.incomplete_reason;  // not a limit: nothing was left to decide
  EXPECT_LT(r.stats.states, full.stats.states);
  EXPECT_EQ(found.load(), PropertyMask{0});  // it stopped before a violation's level

  // The four structural properties settled: the search runs until both
  // violations are found, at the full search's depths, then stops.
  settled = properties::kAllSafety & ~properties::bit(PropertyId::LockOnSender) & ~properties::bit(PropertyId::NoDeadlock);
  const CheckResult part = breadth_first_search(system, def);
  EXPECT_EQ(found.load(), properties::bit(PropertyId::LockOnSender) | properties::bit(PropertyId::NoDeadlock));
  for (PropertyId p : {PropertyId::LockOnSender, PropertyId::NoDeadlock}) {
    const auto& a = part.outcomes[static_cast<std::size_t>(p)];
    const auto& b = full.outcomes[static_cast<std::size_t>(p)];
    EXPECT_EQ(a.verdict, Verdict::Violated);
    ASSERT_TRUE(a.trace && b.trace);
    EXPECT_EQ(a.trace->length(), b.trace->length());
  }
}

// A counterexample rebuilt at the level where it was found, while the
// search goes on (traces_as_found, as the combined engine asks), is the
// one rebuilt at the end: B0L0 at K = 2 with `jostle`, lock-on-sender at
// depth 9 and the deadlock at 15.
TEST(CombinedSearch, TracesRebuiltAsFoundAreTheTracesRebuiltAtTheEnd) {
  const auto m = model_for({.shape = "B0L0", .free_robots = 2, .faults = "jostle"});
  const ProtocolSystem system(*m);
  const CheckResult at_end = breadth_first_search(system, CheckDef{});
  CheckDef def;
  def.traces_as_found = true;
  const CheckResult as_found = breadth_first_search(system, def);
  ASSERT_EQ(at_end.outcomes.size(), as_found.outcomes.size());
  int traces = 0;
  for (std::size_t i = 0; i < at_end.outcomes.size(); ++i) {
    const auto& a = at_end.outcomes[i];
    const auto& b = as_found.outcomes[i];
    EXPECT_EQ(a.verdict, b.verdict);
    ASSERT_EQ(a.trace.has_value(), b.trace.has_value());
    if (!a.trace) continue;
    ++traces;
    EXPECT_EQ(a.trace->states, b.trace->states) << a.property;
    EXPECT_EQ(a.trace->labels, b.trace->labels) << a.property;
  }
  EXPECT_EQ(traces, 2);
  EXPECT_EQ(at_end.outcomes[static_cast<std::size_t>(PropertyId::LockOnSender)].trace->length(), 9u);
  EXPECT_EQ(at_end.outcomes[static_cast<std::size_t>(PropertyId::NoDeadlock)].trace->length(), 15u);
}

// On every pinned instance the full search finishes: the combined engine
// gives its verdicts and its shortest counterexample lengths.
TEST(Combined, AgreesWithTheFullSearch) {
  const std::vector<RunSpec> pinned = {
      {.shape = "B0", .free_robots = 1},
      {.shape = "B0", .free_robots = 2},
      {.shape = "B0", .variant = model::Variant::Hardened, .free_robots = 2},
      {.shape = "B0", .free_robots = 2, .faults = "ir-loss"},
      {.shape = "BB00", .strategy = model::Strategy::SingleEntry, .free_robots = 2},
      {.shape = "B0L0", .free_robots = 2},  // a 15-step deadlock under multiple entries
      {.shape = "B0", .variant = model::Variant::Hardened, .free_robots = 2, .world = model::WorldKind::Permissive},
  };
  for (const RunSpec& spec : pinned) {
    const std::string what = fmt::format("{} {} {} K={} {} {}", spec.shape, model::to_string(spec.strategy),
                                         model::to_string(spec.variant), spec.free_robots, spec.faults,
                                         model::to_string(spec.world));
    const testing::CheckRun full = testing::run_check(spec);
    ASSERT_TRUE(full.result.exhausted) << what;
    const CombinedResult c = run_combined(spec);
    ASSERT_EQ(c.result.outcomes.size(), full.result.outcomes.size()) << what;
    for (std::size_t i = 0; i < c.result.outcomes.size(); ++i) {
      const auto& a = c.result.outcomes[i];
      const auto& b = full.result.outcomes[i];
      EXPECT_EQ(a.verdict, b.verdict) << what << " property " << b.property;
      EXPECT_FALSE(c.outcomes[i].disagreement) << what << " property " << b.property;
      if (b.verdict == Verdict::Violated) {
        ASSERT_TRUE(a.trace.has_value()) << what;
        EXPECT_EQ(a.trace->length(), b.trace->length()) << what << " property " << b.property;
      }
    }
  }
}

// Where the search is stopped by a state limit, Z3's proofs for every K
// still decide: the hardened protocol on B0 at K = 3, 50 states.
TEST(Combined, ProvesWhatTheSearchCannotFinish) {
  const RunSpec spec{.shape = "B0", .variant = model::Variant::Hardened, .free_robots = 3, .max_states = 50};
  const testing::CheckRun alone = testing::run_check(spec);
  for (const auto& o : alone.result.outcomes) EXPECT_EQ(o.verdict, Verdict::Incomplete);
  const CombinedResult c = run_combined(spec);
  EXPECT_FALSE(c.result.exhausted);
  ASSERT_EQ(c.outcomes.size(), 6u);
  for (const CombinedOutcome& o : c.outcomes) {
    EXPECT_EQ(o.verdict, Verdict::Holds) << o.property;
    EXPECT_TRUE(o.proved_for_every_k) << o.property;
    EXPECT_FALSE(o.searched_to_the_end) << o.property;
  }
  EXPECT_TRUE(c.result.incomplete_reason.empty()) << c.result.incomplete_reason;  // nothing is left open
  EXPECT_TRUE(c.proof.all_k);
}

// Single entry, paper, bus-loss is one the Z3 engine does not encode.
TEST(Combined, RefusesAnInstanceZ3DoesNotEncodeBeforeSearching) {
  const auto m = model_for({.shape = "B0", .strategy = model::Strategy::SingleEntry, .free_robots = 2, .faults = "bus-loss"});
  CombinedDef def;
  def.search.max_states = 1;  // were it searched first, this would end the search, not throw
  try {
    combined_check(*m, def);
    FAIL() << "combined_check accepted an instance the Z3 engine does not encode";
  } catch (const SymbolicUnsupported& e) {
    EXPECT_NE(std::string(e.what()).find("bus-loss"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace morphcheck::checker
