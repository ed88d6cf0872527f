// `check --property ...,always-assemblable,eventually-assembled --fairness F`
// through the built binary: verdicts, exit codes, the JSON member, and a
// lasso written with loop_start and printed with its cycle marked.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_command.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;

TEST(LivenessCli, HoldsAndViolatedGiveTheExitCodes) {
  const CommandResult ok = run_morphcheck({"check", "B0", "--property", "all,always-assemblable,eventually-assembled",
                                           "--fairness", "strong", "-q"});
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("eventually-assembled (strong) holds"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("completion: fewest"), std::string::npos) << ok.out;
  const CommandResult bad = run_morphcheck({"check", "B0", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off", "--property",
                                            "always-assemblable", "--json", "-q"});
  EXPECT_EQ(bad.exit_code, 1);
  const json doc = json::parse(bad.out);
  EXPECT_EQ(doc.at("liveness").at("verdicts").at(0).at("verdict"), "violated");
  EXPECT_TRUE(doc.at("liveness").at("metrics").at("expected_steps").is_null()) << "completion is not almost sure";
  EXPECT_EQ(run_morphcheck({"check", "B0", "--property", "eventually-assembled", "--fairness", "sometimes"}).exit_code, 2);
  const CommandResult limited = run_morphcheck({"check", "BL00", "--property", "always-assemblable", "--max-states", "5", "-q"});
  EXPECT_EQ(limited.exit_code, 3) << limited.out;
}

TEST(LivenessCli, ALassoIsWrittenWithLoopStartAndPrintedWithItsCycleMarked) {
  const auto file = std::filesystem::temp_directory_path() / ("morphcheck_lasso_" + std::to_string(::getpid()) + ".json");
  // With jostling, a robot of the hardened variant may stall every time its
  // turn comes: a weakly fair livelock.
  const CommandResult r = run_morphcheck({"check", "BL00", "--variant", "hardened", "-k", "2", "--property",
                                          "eventually-assembled", "--trace", file.string(), "-q"});
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const json t = json::parse(text.str());
  ASSERT_TRUE(t.at("loop_start").is_number_integer());
  const int loop = t.at("loop_start").get<int>();
  EXPECT_LT(loop, static_cast<int>(t.at("steps").size()));
  EXPECT_EQ(t.at("configuration").at("property"), "eventually-assembled");
  const CommandResult shown = run_morphcheck({"trace", file.string()});
  EXPECT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_NE(shown.out.find("-- the cycle starts here --"), std::string::npos) << shown.out;
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace morphcheck::testing
