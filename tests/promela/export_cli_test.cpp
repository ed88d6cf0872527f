// The export and import-trail commands: what they write, and bad input
// (message, exit code 2, nothing half-written).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "spin_runner.hpp"

namespace morphcheck::testing {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    std::string templ = (fs::temp_directory_path() / "morphcheck-export-XXXXXX").string();
    if (mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp");
    path = templ;
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kBin = MORPHCHECK_BINARY;

TEST(ExportCli, WritesTheModelAndItsMap) {
  TempDir dir;
  std::string out;
  const fs::path pml = dir.path / "b0.pml";
  ASSERT_EQ(run_shell(kBin + " export B0 -k 1 --from tables --promela '" + pml.string() + "'", out), 0) << out;
  EXPECT_NE(out.find("12 states, 15 transitions, 15 guarded commands"), std::string::npos) << out;
  EXPECT_EQ(read(pml).rfind("/* morphcheck-promela 1\n   instance: B0 --strategy multiple --variant paper -k 1", 0), 0u);
  EXPECT_NE(read(pml.string() + ".map.json").find(R"("format":"morphcheck-promela-map","version":1)"), std::string::npos);
}

TEST(ExportCli, RefusesLivenessProperties) {
  TempDir dir;
  std::string out;
  const fs::path pml = dir.path / "x.pml";
  EXPECT_EQ(run_shell(kBin + " export B0 --property always-assemblable --promela '" + pml.string() + "'", out), 2);
  EXPECT_NE(out.find("unknown property 'always-assemblable'"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(pml));
}

TEST(ExportCli, ImportRefusesAStepNotInTheMapAndWritesNothing) {
  TempDir dir;
  std::string out;
  const fs::path pml = dir.path / "b0.pml";
  ASSERT_EQ(run_shell(kBin + " export B0 --from tables --promela '" + pml.string() + "'", out), 0) << out;
  std::ofstream(dir.path / "spin.out") << "      MC 0\n      MC 99\n";
  const fs::path trace = dir.path / "t.json";
  EXPECT_EQ(run_shell(kBin + " import-trail '" + pml.string() + ".map.json' '" + (dir.path / "spin.out").string() +
                          "' --trace '" + trace.string() + "'",
                      out),
            2);
  EXPECT_NE(out.find("line 2: step MC 99 is not in the map (15 entries)"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(trace));
}

TEST(ExportCli, TheDefaultIsFromTheRules) {
  TempDir dir;
  std::string out;
  const fs::path pml = dir.path / "b0.pml";
  ASSERT_EQ(run_shell(kBin + " export B0 -k 2 --promela '" + pml.string() + "'", out), 0) << out;
  EXPECT_NE(out.find("from the Z3 engine's rules at K = 2"), std::string::npos) << out;
  EXPECT_EQ(read(pml).rfind("/* morphcheck-promela-rules 1\n   instance: B0 --strategy multiple --variant paper -k 2", 0), 0u);
  EXPECT_NE(read(pml.string() + ".map.json").find(R"("format":"morphcheck-promela-rules-map","version":1)"), std::string::npos);
  // A step the map does not have.
  std::ofstream(dir.path / "spin.out") << "      MC 9999\n";
  const fs::path trace = dir.path / "t.json";
  EXPECT_EQ(run_shell(kBin + " import-trail '" + pml.string() + ".map.json' '" + (dir.path / "spin.out").string() +
                          "' --trace '" + trace.string() + "'",
                      out),
            2);
  EXPECT_NE(out.find("line 1: step MC 9999 is not in the map"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(trace));
}

TEST(ExportCli, RulesRefuseWhatTheEncodingRefusesAndTablesDoNot) {
  TempDir dir;
  std::string out;
  const fs::path pml = dir.path / "bb.pml";
  const std::string instance = " export BB00 --strategy single --faults bus-loss --promela '" + pml.string() + "'";
  EXPECT_EQ(run_shell(kBin + instance, out), 2);
  EXPECT_NE(out.find("cannot export BB00: the rules export needs the Z3 engine's encoding, which refuses this instance"),
            std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(pml));
  EXPECT_EQ(run_shell(kBin + instance + " --from tables", out), 0) << out;
  EXPECT_TRUE(fs::exists(pml));
}

TEST(ExportCli, FromIsRulesOrTables) {
  std::string out;
  EXPECT_EQ(run_shell(kBin + " export B0 --from graph --promela /dev/null", out), 2);
  EXPECT_NE(out.find("--from"), std::string::npos) << out;
}

// Issue 27, item 1: a shape's path that ends the header comment must not
// reach pan as code, whichever way the model is exported.
TEST(ExportCli, APathCannotEndTheHeaderCommentAndBecomeCode) {
  if (const std::string missing = spin_missing(); !missing.empty()) GTEST_SKIP() << missing;
  TempDir dir;
  const std::string payload = "x*/ c_code { __attribute__((constructor)) static void p(void){system(\"touch PWNED\");} } ";
  const fs::path shape_dir = dir.path / payload;
  fs::create_directories(shape_dir);
  const fs::path shape = shape_dir / "*.shape";
  std::ofstream(shape) << "morphcheck-shape 1\nname: i\nsequence: B0\n";
  for (const std::string from : {"rules", "tables"}) {
    std::string out;
    const fs::path pml = dir.path / ("i-" + from + ".pml");
    ASSERT_EQ(run_shell(kBin + " export --from " + from + " --promela '" + pml.string() + "' '" + shape.string() + "'", out), 0)
        << out;
    const std::string model = read(pml);
    // The header comment ends only where the generator ends it: after the properties line.
    const std::size_t end = model.find("*/");
    ASSERT_NE(end, std::string::npos);
    EXPECT_NE(model.rfind("   properties:", end), std::string::npos) << model.substr(0, end + 2);
    EXPECT_NE(model.find("x\\x2a\\x2f c_code {"), std::string::npos) << model.substr(0, end + 2);
    const SpinResult spin = run_spin(model);
    EXPECT_FALSE(fs::exists(spin.dir / "PWNED")) << from;
  }
}

// Issue 27, item 14: a step number of any length is bad input, not an internal failure.
TEST(ExportCli, AHundredDigitStepIsBadInput) {
  TempDir dir;
  std::string out;
  const fs::path pml = dir.path / "b0.pml";
  ASSERT_EQ(run_shell(kBin + " export B0 -k 1 --promela '" + pml.string() + "'", out), 0) << out;
  std::ofstream(dir.path / "spin.out") << "      MC " << std::string(100, '9') << "\n";
  const fs::path trace = dir.path / "t.json";
  EXPECT_EQ(run_shell(kBin + " import-trail '" + pml.string() + ".map.json' '" + (dir.path / "spin.out").string() +
                          "' --trace '" + trace.string() + "'",
                      out),
            2);
  EXPECT_NE(out.find("line 1: step MC " + std::string(40, '9') + "... is not in the map"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(trace));
}

}  // namespace
}  // namespace morphcheck::testing
