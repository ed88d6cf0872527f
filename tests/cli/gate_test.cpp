// The CI gate (issue 7): every shape up to 5 robots, both strategies, the
// hardened variant, K = 2, IR loss, every safety property and
// always-assemblable must hold, except where the geometry condemns a shape,
// and those must be listed, not hidden. About 30 s in the default
// (RelWithDebInfo) build on 2 cores.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_command.hpp"

namespace morphcheck::testing {
namespace {

TEST(Gate, HardenedVariantHoldsForEveryShapeUpToFiveRobots) {
  const auto junit = std::filesystem::temp_directory_path() / ("morphcheck_gate_" + std::to_string(::getpid()) + ".xml");
  const CommandResult r = run_morphcheck({"sweep", "--max-robots", "5", "--strategy", "single,multiple", "--variant",
                                          "hardened", "-k", "2", "--faults", "ir-loss", "--property",
                                          "all,always-assemblable", "--jobs", "2", "--junit", junit.string(), "-q"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  // Condemned shapes are named with their reason in the table's output and
  // skipped (with the reason) in the JUnit file.
  EXPECT_NE(r.out.find("condemned by the geometry (no search):\n  "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not embeddable"), std::string::npos);
  std::ifstream in(junit);
  std::stringstream xml;
  xml << in.rdbuf();
  EXPECT_NE(xml.str().find("<skipped message=\"condemned by the geometry: "), std::string::npos);
  EXPECT_EQ(xml.str().find("<failure"), std::string::npos);
  std::filesystem::remove(junit);
}

}  // namespace
}  // namespace morphcheck::testing
