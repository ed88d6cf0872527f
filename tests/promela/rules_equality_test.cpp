// The rules export (`export --promela --from rules`): SPIN's full search on
// the Z3 engine's transition system, written as Promela without exploring
// anything, finds exactly the states `check` stores and the same verdicts;
// its trails read back into traces the verifier accepts; a rule dropped
// changes SPIN's count; the instances the encoding refuses are refused
// with the reason. pan is compiled with -O0 (a few seconds each).

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "check_fixture.hpp"
#include "morphcheck/promela/export.hpp"
#include "morphcheck/reports/trace_builder.hpp"
#include "morphcheck/reports/trace_verify.hpp"
#include "spin_runner.hpp"

namespace morphcheck::testing {
namespace {

using properties::PropertyId;

struct RulesCase {
  const char* name;
  RunSpec spec;
};

void PrintTo(const RulesCase& c, std::ostream* os) { *os << c.name; }

promela::Export rules_export(const CheckRun& run, checker::PropertyMask properties) {
  promela::ExportDef def;
  def.properties = properties;
  def.instance_text = "test";
  return promela::export_promela_rules(*run.system, def);
}

class RulesEquality : public ::testing::TestWithParam<RulesCase> {};

TEST_P(RulesEquality, SpinFindsChecksStatesAndVerdicts) {
  if (const std::string why = spin_missing(); !why.empty()) GTEST_SKIP() << "SPIN comparison skipped: " << why;
  const RulesCase& c = GetParam();
  const CheckRun run = run_check(c.spec);
  ASSERT_TRUE(run.result.exhausted) << "the check did not run to the end";
  const promela::Export e = rules_export(run, c.spec.properties);
  const SpinResult spin = run_spin(e.promela);
  EXPECT_EQ(spin.violated, violated_names(run)) << spin.report;
  // One d_step per rule, no intermediate state, and the counter view is a
  // bijection of the model's states: the same number (pan -c0 goes past
  // every error, as check does until every property is decided).
  EXPECT_EQ(spin.stored, run.result.stats.states) << spin.report;
  if (violated_names(run).empty()) {
    EXPECT_EQ(spin.errors, 0) << spin.report;
  }
  std::filesystem::remove_all(spin.dir);
}

RunSpec spec(const char* shape, model::Strategy strategy, int k, const char* faults = "none",
             model::Variant variant = model::Variant::Paper) {
  RunSpec s;
  s.shape = shape;
  s.strategy = strategy;
  s.free_robots = k;
  s.faults = faults;
  s.variant = variant;
  return s;
}

// Golden cases: B0 and organism 1 at K = 1 and 2, shapes of 3 and 4
// robots at K = 2, with and without IR loss, both strategies, both
// variants; several have violated properties (the verdicts must match too).
INSTANTIATE_TEST_SUITE_P(
    Instances, RulesEquality,
    ::testing::Values(RulesCase{"B0_multiple_K1", spec("B0", kMultiple, 1)},
                      RulesCase{"B0_single_K2", spec("B0", kSingle, 2)},
                      RulesCase{"B0_multiple_K2_ir_loss", spec("B0", kMultiple, 2, "ir-loss")},
                      RulesCase{"B0_hardened_K2_ir_loss", spec("B0", kMultiple, 2, "ir-loss", model::Variant::Hardened)},
                      RulesCase{"organism1_single_K1", spec("organism1", kSingle, 1)},
                      RulesCase{"organism1_multiple_K1", spec("organism1", kMultiple, 1)},
                      RulesCase{"organism1_single_K2", spec("organism1", kSingle, 2)},
                      RulesCase{"organism1_multiple_K2", spec("organism1", kMultiple, 2)},
                      RulesCase{"organism1_multiple_K1_ir_loss", spec("organism1", kMultiple, 1, "ir-loss")},
                      RulesCase{"BB00_multiple_K2_ir_loss", spec("BB00", kMultiple, 2, "ir-loss")},
                      RulesCase{"BLR000_single_K2", spec("BLR000", kSingle, 2)},
                      RulesCase{"BLR000_single_K2_ir_loss", spec("BLR000", kSingle, 2, "ir-loss")},
                      RulesCase{"BBB000_multiple_K2", spec("BBB000", kMultiple, 2)},
                      RulesCase{"BB00_hardened_single_K2_ir_loss", spec("BB00", kSingle, 2, "ir-loss", model::Variant::Hardened)}),
    [](const ::testing::TestParamInfo<RulesCase>& p) { return std::string(p.param.name); });

/// Exports from the rules, lets SPIN stop at the first error, replays the
/// trail with `spin -t` and reads it back.
promela::ImportedTrail rules_counterexample(const CheckRun& run, checker::PropertyMask props) {
  const promela::Export e = rules_export(run, props);
  const SpinResult spin = run_spin(e.promela, "-c1");
  EXPECT_EQ(spin.errors, 1) << spin.report;
  std::string out;
  EXPECT_EQ(run_shell("cd '" + spin.dir.string() + "' && spin -t model.pml", out), 0) << out;
  std::filesystem::remove_all(spin.dir);
  return promela::import_trail(*run.system, e.map_json, out, props);
}

TEST(RulesTrail, DeadlockTrailReplaysAsAVerifiedTrace) {
  if (const std::string why = spin_missing(); !why.empty()) GTEST_SKIP() << "SPIN comparison skipped: " << why;
  RunSpec s = spec("B0", kMultiple, 2, "ir-loss:docking-ready,jostle");
  s.properties = properties::bit(PropertyId::NoDeadlock);
  const CheckRun run = run_check(s);
  ASSERT_EQ(run.verdict(PropertyId::NoDeadlock), checker::Verdict::Violated);
  const promela::ImportedTrail trail = rules_counterexample(run, s.properties);
  EXPECT_EQ(trail.property, PropertyId::NoDeadlock);
  EXPECT_GE(trail.path.length(), run.outcome(PropertyId::NoDeadlock).depth);  // check's is a shortest one
  const reports::Trace trace = reports::build_trace(*run.system, trail.path, trail.property, "B0");
  const reports::TraceVerification v = reports::verify_trace(trace, "spin trail");
  EXPECT_TRUE(v.complete) << v.summary;
}

TEST(RulesTrail, AssertionTrailReplaysAsAVerifiedTrace) {
  if (const std::string why = spin_missing(); !why.empty()) GTEST_SKIP() << "SPIN comparison skipped: " << why;
  RunSpec s = spec("organism1", kSingle, 1);
  s.mutation = model::Mutation::BeaconStaysOn;
  s.properties = properties::bit(PropertyId::BeaconDiscipline);
  const CheckRun run = run_check(s);
  ASSERT_EQ(run.verdict(PropertyId::BeaconDiscipline), checker::Verdict::Violated);
  const promela::ImportedTrail trail = rules_counterexample(run, s.properties);
  EXPECT_EQ(trail.property, PropertyId::BeaconDiscipline);
  const reports::Trace trace = reports::build_trace(*run.system, trail.path, trail.property, "organism1");
  const reports::TraceVerification v = reports::verify_trace(trace, "spin trail");
  EXPECT_TRUE(v.complete) << v.summary;
}

TEST(RulesTrail, AStepWhoseGuardIsFalseIsRefused) {
  const CheckRun run = run_check(spec("B0", kMultiple, 1));
  const promela::Export e = rules_export(run, properties::kAllSafety);
  // In the initial state only the seed's recruitment start is enabled; find
  // a command that is not (the one after it) and feed it.
  try {
    promela::import_trail(*run.system, e.map_json, "MC 0\nMC 0\n", properties::kAllSafety);
    FAIL() << "a trail that is no run of the model was read back";
  } catch (const promela::ExportError& err) {
    EXPECT_NE(std::string(err.what()).find("step MC 0 does not apply here"), std::string::npos) << err.what();
  }
}

TEST(RulesTrail, AMapOfOtherRulesIsRefused) {
  const CheckRun run = run_check(spec("B0", kMultiple, 1));
  promela::Export e = rules_export(run, properties::kAllSafety);
  const std::size_t at = e.map_json.find("\"digest\":\"");
  ASSERT_NE(at, std::string::npos);
  e.map_json[at + 10] = e.map_json[at + 10] == '0' ? '1' : '0';
  try {
    promela::import_trail(*run.system, e.map_json, "", properties::kAllSafety);
    FAIL() << "a map of other rules was accepted";
  } catch (const promela::ExportError& err) {
    EXPECT_NE(std::string(err.what()).find("other rules"), std::string::npos) << err.what();
  }
}

// The equality can fail: one rule less, other states.
TEST(RulesExport, ADroppedRuleChangesSpinsCount) {
  if (const std::string why = spin_missing(); !why.empty()) GTEST_SKIP() << "SPIN comparison skipped: " << why;
  const CheckRun run = run_check(spec("organism1", kSingle, 1));
  const promela::Export e = rules_export(run, properties::kAllSafety);
  // The 40th command (a free robot's step; SPIN then stores 44 states, not 246).
  std::size_t line = 0;
  for (int i = 0; i < 40; ++i) {
    line = e.promela.find("\n  :: d_step", line + 1);
    ASSERT_NE(line, std::string::npos);
  }
  std::string dropped = e.promela;
  dropped.erase(line, dropped.find('\n', line + 1) - line);
  const SpinResult spin = run_spin(dropped);
  EXPECT_NE(spin.stored, run.result.stats.states) << spin.report;
  std::filesystem::remove_all(spin.dir);
}

TEST(RulesExport, HeaderAndMapNameTheirFormats) {
  const CheckRun run = run_check(spec("B0", kMultiple, 1));
  const promela::Export e = rules_export(run, properties::kAllSafety);
  EXPECT_EQ(e.promela.rfind("/* morphcheck-promela-rules 1\n   instance: test\n", 0), 0u) << e.promela.substr(0, 200);
  EXPECT_NE(e.map_json.find(R"("format":"morphcheck-promela-rules-map","version":1)"), std::string::npos) << e.map_json.substr(0, 200);
  EXPECT_EQ(e.states, 0u) << "nothing is explored";
  EXPECT_GT(e.entries, 0u);
}

TEST(RulesExport, RefusesWhatTheEncodingRefuses) {
  const CheckRun run = run_check(spec("BB00", kSingle, 1, "bus-loss"));
  try {
    rules_export(run, properties::kAllSafety);
    FAIL() << "single entry, paper, bus-loss was exported from rules";
  } catch (const promela::ExportError& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("does not encode single entry, paper variant, with bus-loss"), std::string::npos) << what;
    EXPECT_NE(what.find("--from tables"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace morphcheck::testing
