// A SPIN counterexample on the exported model reads back into a
// morphcheck-trace that the trace verifier accepts step by step
// (reports/trace_verify.hpp): F5 (a lost MSG-DockingReady deadlocks, B0,
// K = 1) and a planted bug caught by an assertion.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "check_fixture.hpp"
#include "morphcheck/promela/export.hpp"
#include "morphcheck/reports/trace_builder.hpp"
#include "morphcheck/reports/trace_verify.hpp"
#include "spin_runner.hpp"

namespace morphcheck::testing {
namespace {

using properties::PropertyId;

/// Exports, lets SPIN find the first error, replays its trail with `spin -t`
/// and reads that back.
promela::ImportedTrail spin_counterexample(const CheckRun& run, checker::PropertyMask props, std::string& spin_output) {
  promela::ExportDef def;
  def.properties = props;
  const promela::Export e = promela::export_promela(*run.system, def);
  const SpinResult spin = run_spin(e.promela, "-c1");
  EXPECT_EQ(spin.errors, 1) << spin.report;
  const int rc = run_shell("cd '" + spin.dir.string() + "' && spin -t model.pml", spin_output);
  EXPECT_EQ(rc, 0) << spin_output;
  std::filesystem::remove_all(spin.dir);
  return promela::import_trail(*run.system, e.map_json, spin_output, props);
}

TEST(SpinTrail, DeadlockTrailReplaysAsAVerifiedTrace) {
  if (const std::string why = spin_missing(); !why.empty()) GTEST_SKIP() << "SPIN comparison skipped: " << why;
  RunSpec s;
  s.shape = "B0";
  s.faults = "ir-loss:docking-ready";
  s.docking_give_up = model::DockingGiveUp::Off;  // F5 deadlocks in the paper's FSM only
  s.properties = properties::bit(PropertyId::NoDeadlock);
  const CheckRun run = run_check(s);
  ASSERT_EQ(run.verdict(PropertyId::NoDeadlock), checker::Verdict::Violated);
  std::string out;
  const promela::ImportedTrail trail = spin_counterexample(run, s.properties, out);
  EXPECT_EQ(trail.property, PropertyId::NoDeadlock);
  EXPECT_GE(trail.path.length(), 6u) << out;  // check's shortest is 6 steps; SPIN's depth-first one may be longer
  const reports::Trace trace = reports::build_trace(*run.system, trail.path, trail.property, "B0");
  const reports::TraceVerification v = reports::verify_trace(trace, "spin trail");
  EXPECT_TRUE(v.complete) << v.summary;
}

TEST(SpinTrail, AssertionTrailReplaysAsAVerifiedTrace) {
  if (const std::string why = spin_missing(); !why.empty()) GTEST_SKIP() << "SPIN comparison skipped: " << why;
  RunSpec s;
  s.shape = "B0";
  s.mutation = model::Mutation::BeaconStaysOn;
  s.properties = properties::bit(PropertyId::BeaconDiscipline);
  const CheckRun run = run_check(s);
  ASSERT_EQ(run.verdict(PropertyId::BeaconDiscipline), checker::Verdict::Violated);
  std::string out;
  const promela::ImportedTrail trail = spin_counterexample(run, s.properties, out);
  EXPECT_EQ(trail.property, PropertyId::BeaconDiscipline);
  const reports::Trace trace = reports::build_trace(*run.system, trail.path, trail.property, "B0");
  const reports::TraceVerification v = reports::verify_trace(trace, "spin trail");
  EXPECT_TRUE(v.complete) << v.summary;
}

TEST(SpinTrail, AStepThatDoesNotFitIsRefused) {
  RunSpec s;
  s.shape = "B0";
  const CheckRun run = run_check(s);
  promela::ExportDef def;
  const promela::Export e = promela::export_promela(*run.system, def);
  // Entry 0 fits the initial state; entry 0 again does not fit its successor.
  try {
    promela::import_trail(*run.system, e.map_json, "MC 0\nMC 0\n", def.properties);
    FAIL() << "a trail that is no run of the model was read back";
  } catch (const promela::ExportError& err) {
    EXPECT_NE(std::string(err.what()).find("line 2: step MC 0"), std::string::npos) << err.what();
  }
}

// A map of the wrong shape is an ExportError naming the map, never a JSON
// library exception (issue 27: `import-trail` exited 1 with "failed:
// [json.exception.type_error.305]" for "entries": 5).
TEST(SpinTrail, AMapOfTheWrongShapeIsAnExportError) {
  RunSpec s;
  s.shape = "B0";
  const CheckRun run = run_check(s);
  promela::ExportDef def;
  const nlohmann::json good = nlohmann::json::parse(promela::export_promela(*run.system, def).map_json);
  std::vector<nlohmann::json> bad(7, good);
  bad[0]["entries"] = 5;
  bad[1]["entries"] = nlohmann::json::array({5});
  bad[2]["entries"][0]["key"] = "x";
  bad[3]["format"] = 7;
  bad[4] = nlohmann::json::array();
  bad[5]["entries"] = nlohmann::json::object({{"0", 1}});
  bad[6]["entries"][0]["key"][0] = 3.33333e+52;  // found by fuzz_map: converting it to an integer was undefined behaviour
  for (const nlohmann::json& map : bad) {
    try {
      promela::import_trail(*run.system, map.dump(), "MC 0\n", def.properties);
      ADD_FAILURE() << "read: " << map.dump().substr(0, 200);
    } catch (const promela::ExportError& e) {
      EXPECT_NE(std::string(e.what()).find("map"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace morphcheck::testing
