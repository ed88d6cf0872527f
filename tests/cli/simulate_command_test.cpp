// `morphcheck simulate`, run as a user would, on tiny runs: exit codes for
// bad input, the JSON report's keys, and the same seed giving the same report.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <regex>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;

const std::vector<std::string> kTiny = {"simulate", "--shape", "B0", "--robots", "20", "--seed", "3", "--time-limit", "900"};

std::vector<std::string> with(std::vector<std::string> args, std::initializer_list<std::string> more) {
  args.insert(args.end(), more);
  return args;
}

TEST(SimulateCommand, JsonHasTheDocumentedKeys) {
  const CommandResult r = run_morphcheck(with(kTiny, {"--json"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["format"], "morphcheck-simulation");
  EXPECT_EQ(j["version"], 1);
  for (const char* key : {"config", "events", "cycles", "all_finished", "totals", "simulated_s", "trajectory_hash"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"dockings", "expellings", "recoveries"}) EXPECT_TRUE(j["totals"].contains(key)) << key;
  ASSERT_EQ(j["cycles"].size(), 1u);
  for (const char* key : {"seed_s", "first_dock_s", "finished_s", "completion_s", "disassembled_s", "dockings", "finished"}) {
    EXPECT_TRUE(j["cycles"][0].contains(key)) << key;
  }
  EXPECT_TRUE(j["all_finished"].get<bool>()) << r.out;
  EXPECT_EQ(j["events"][0]["event"], "seed-chosen");
}

TEST(SimulateCommand, TheSameSeedPrintsTheSameReport) {
  const CommandResult a = run_morphcheck(with(kTiny, {"--json"}));
  const CommandResult b = run_morphcheck(with(kTiny, {"--json"}));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
}

TEST(SimulateCommand, TextPrintsEventsAndASummary) {
  const CommandResult r = run_morphcheck(kTiny);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("seed chosen"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("shape finished"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("disassembly done"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("summary"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("dockings 1"), std::string::npos) << r.out;
}

TEST(SimulateCommand, BadInputExitsWithTwo) {
  const std::vector<std::vector<std::string>> bad = {
      {"simulate", "--shape", "B0", "--strategy", "both"},
      {"simulate", "--shape", "B0", "--variant", "strict"},
      {"simulate", "--shape", "B0", "--faults", "gremlins"},
      {"simulate", "--shape", "B0", "--robots", "0"},
      {"simulate", "--shape", "organism2", "--robots", "5"},
      {"simulate", "--shape", "no-such-shape"},
      {"simulate", "--shape", "B0", "--svg-at", "ten"},
      {"simulate", "--shape", "B0", "--time-limit", "-1"},
      {"simulate"},
  };
  for (const auto& args : bad) {
    const CommandResult r = run_morphcheck(args);
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_FALSE(r.err.empty()) << args.back();
  }
}

TEST(SimulateCommand, WritesSnapshotsAndAnAnimation) {
  const auto dir = std::filesystem::temp_directory_path() / "morphcheck-simulate-test";
  std::filesystem::create_directories(dir);
  const std::string page = (dir / "run.html").string();
  const CommandResult r =
      run_morphcheck(with(kTiny, {"--svg-at", "0,60", "--svg-prefix", (dir / "snap").string(), "--animate", page}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "snap-0.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir / "snap-60.svg"));
  EXPECT_GT(std::filesystem::file_size(page), 1000u);
  std::filesystem::remove_all(dir);
}

std::string run_shell(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  pclose(pipe);
  return out;
}

// The page of a protocol run, played by a real headless browser (Debian's
// chromium): the page's script reports how many frames it loaded and that it
// drew, and the legend holds the protocol's state names.
TEST(SimulateCommand, TheAnimationPlaysInAHeadlessBrowser) {
  const auto dir = std::filesystem::temp_directory_path() / "morphcheck-simulate-browser-test";
  std::filesystem::create_directories(dir);
  const std::string page = (dir / "run.html").string();
  const CommandResult r = run_morphcheck(with(kTiny, {"--animate", page}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const char* chromium = "/usr/bin/chromium";
  if (!std::filesystem::exists(chromium)) GTEST_SKIP() << "no /usr/bin/chromium: the page was not opened";
  const std::string dom = run_shell(std::string("timeout 120 ") + chromium +
                                    " --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir=" +
                                    (dir / "profile").string() + " --dump-dom file://" + page + " 2>/dev/null");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex(R"re(<span id="frame-count">(\d+)</span>)re"))) << dom.substr(0, 2000);
  EXPECT_GT(std::stoi(m[1].str()), 10);
  EXPECT_NE(dom.find("data-rendered"), std::string::npos);
  EXPECT_NE(dom.find("InOrganism"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace morphcheck::testing
