// SPIN's full search on `export --promela`'s model finds what `check`
// finds: the same verdict per property and exactly as many states (both
// searches run to the end: check has a property left undecided, pan -c0
// goes past every error).
// The instances are small (pan compiled with -O0, a few seconds each).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "check_fixture.hpp"
#include "morphcheck/promela/export.hpp"
#include "spin_runner.hpp"

namespace morphcheck::testing {
namespace {

using properties::PropertyId;

struct Case {
  const char* name;
  RunSpec spec;
  bool slow = false;  // run only with MORPHCHECK_SPIN_SLOW set
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

promela::Export export_of(const CheckRun& run, checker::PropertyMask properties) {
  promela::ExportDef def;
  def.properties = properties;
  def.instance_text = "test";
  return promela::export_promela(*run.system, def);
}

class SpinEquality : public ::testing::TestWithParam<Case> {};

TEST_P(SpinEquality, SameVerdictsAndStates) {
  if (const std::string why = spin_missing(); !why.empty()) GTEST_SKIP() << "SPIN comparison skipped: " << why;
  const Case& c = GetParam();
  if (c.slow && std::getenv("MORPHCHECK_SPIN_SLOW") == nullptr) {
    GTEST_SKIP() << c.name << ": pan of 7,305 commands takes minutes to compile; set MORPHCHECK_SPIN_SLOW=1 to run it";
  }
  const CheckRun run = run_check(c.spec);
  ASSERT_TRUE(run.result.exhausted) << "the check did not run to the end";
  const promela::Export e = export_of(run, c.spec.properties);
  EXPECT_EQ(e.states, run.result.stats.states) << "the tabulation explores what check explores";
  const SpinResult spin = run_spin(e.promela);
  const std::set<std::string> expected = violated_names(run);
  EXPECT_EQ(spin.violated, expected) << spin.report;
  // One d_step per model step, no intermediate state: the same states
  // (pan -c0 goes on past every error, as check does until every property is decided).
  EXPECT_EQ(spin.stored, run.result.stats.states) << spin.report;
  if (expected.empty()) {
    EXPECT_EQ(spin.errors, 0);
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

constexpr auto kSingle = model::Strategy::SingleEntry;
constexpr auto kMultiple = model::Strategy::MultipleEntries;

INSTANTIATE_TEST_SUITE_P(
    SmallInstances, SpinEquality,
    ::testing::Values(Case{"B0_multiple_K1", spec("B0", kMultiple, 1)},
                      Case{"B0_single_K1", spec("B0", kSingle, 1)},
                      Case{"B0_K1_docking_ready_lost", spec("B0", kMultiple, 1, "ir-loss:docking-ready")},
                      Case{"organism1_single_K1", spec("organism1", kSingle, 1)},
                      Case{"organism1_multiple_K1", spec("organism1", kMultiple, 1)},
                      Case{"organism2_multiple_K1", spec("organism2", kMultiple, 1), true},
                      Case{"B0_hardened_K2_plain", spec("B0", kMultiple, 2, "none", model::Variant::Hardened)},
                      Case{"BB00_multiple_K2", spec("BB00", kMultiple, 2)},
                      Case{"BLR000_single_K2", spec("BLR000", kSingle, 2)},
                      Case{"BBB000_multiple_K2", spec("BBB000", kMultiple, 2)},
                      Case{"BB00_single_K2_bus_loss", spec("BB00", kSingle, 2, "bus-loss")},
                      Case{"BB00_hardened_K2_ir_loss", spec("BB00", kMultiple, 2, "ir-loss", model::Variant::Hardened)}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

TEST(SpinExport, HeaderNamesFormatVersionAndInstance) {
  const CheckRun run = run_check(spec("B0", kMultiple, 1));
  promela::ExportDef def;
  def.instance_text = "B0 --strategy multiple -k 1";
  const promela::Export e = promela::export_promela(*run.system, def);
  EXPECT_EQ(e.promela.rfind("/* morphcheck-promela 1\n   instance: B0 --strategy multiple -k 1\n", 0), 0u) << e.promela.substr(0, 200);
  EXPECT_NE(e.map_json.find(R"("format":"morphcheck-promela-map","version":1)"), std::string::npos);
}

TEST(SpinExport, RefusesBeyondItsStateLimit) {
  const CheckRun run = run_check(spec("organism1", kSingle, 1));
  promela::ExportDef def;
  def.max_states = 10;
  try {
    promela::export_promela(*run.system, def);
    FAIL() << "an instance beyond --max-states was exported";
  } catch (const promela::ExportError& e) {
    EXPECT_NE(std::string(e.what()).find("more than 10 states"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace morphcheck::testing

namespace morphcheck::testing {
namespace {

// The equality is a test that can fail: a model with one command less
// (one local rule of the model dropped) has other states.
TEST(SpinExport, ADroppedCommandChangesSpinsCount) {
  if (const std::string why = spin_missing(); !why.empty()) GTEST_SKIP() << "SPIN comparison skipped: " << why;
  const CheckRun run = run_check(spec("organism1", kSingle, 1));
  const promela::Export e = export_of(run, properties::kAllSafety);
  const std::size_t line = e.promela.rfind("\n  :: d_step", e.promela.find("MC 100\\n"));
  ASSERT_NE(line, std::string::npos);
  std::string dropped = e.promela;
  dropped.erase(line, dropped.find('\n', line + 1) - line);
  const SpinResult spin = run_spin(dropped);
  EXPECT_NE(spin.stored, run.result.stats.states) << spin.report;
  std::filesystem::remove_all(spin.dir);
}

}  // namespace
}  // namespace morphcheck::testing
