// `morphcheck simulate`, run as a user would, on tiny runs: exit codes for
// bad input, the JSON report's keys, and the same seed giving the same report.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <nlohmann/json.hpp>

#include "headless_chromium.hpp"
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
  EXPECT_EQ(j["version"], 2);
  for (const char* key : {"config", "events", "cycles", "all_finished", "totals", "simulated_s", "trajectory_hash",
                          "physical"}) {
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

// Every run watches no-double-docking and no-overlap on bodies and latches
// (the exclusive world makes them true by construction in the model).
TEST(SimulateCommand, EveryRunMonitorsDoubleDockingAndOverlapPhysically) {
  const CommandResult r = run_morphcheck(with(kTiny, {"--json"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const json p = j["physical"];
  EXPECT_EQ(p["format"], "morphcheck-physical");
  EXPECT_EQ(p["version"], 1);
  EXPECT_EQ(p["counts"], json({{"no-double-docking", 0}, {"no-overlap", 0}}));
  EXPECT_TRUE(p["violations"].empty());
  EXPECT_DOUBLE_EQ(p["overlap_tolerance_m"].get<double>(), 0.01);
  EXPECT_EQ(p["periods_checked"].get<double>(), std::round(j["simulated_s"].get<double>() * 10) + 1);
  const CommandResult text = run_morphcheck(kTiny);
  EXPECT_NE(text.out.find("physical monitors ("), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("overlap beyond 1.0 cm): no double docking, no overlap"), std::string::npos) << text.out;
}

TEST(SimulateCommand, ConformanceReportsTheRulesPhysicsTook) {
  const CommandResult r = run_morphcheck(with(kTiny, {"--json", "--conformance"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json c = json::parse(r.out)["conformance"];
  EXPECT_EQ(c["format"], "morphcheck-conformance");
  EXPECT_EQ(c["version"], 1);
  EXPECT_EQ(c["changes"], c["explained"]);
  EXPECT_TRUE(c["missing"].empty());
  EXPECT_EQ(c["taken"]["sense-lock:Docking"], 1);
  for (const char* key : {"offered", "incomplete", "cycles_checked", "cycles_complete"}) EXPECT_TRUE(c.contains(key)) << key;
}

// organism 1, paper, no fault: a newcomer flush in Docking gives up after
// 10 s (the controller's stuck-docking give-up), which the model's Docking
// cannot do without `stall`.
TEST(SimulateCommand, AStepTheModelLacksExitsOne) {
  const CommandResult r = run_morphcheck({"simulate", "--shape", "organism1", "--strategy", "single", "--seed", "1",
                                          "--time-limit", "160", "--conformance"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("MISSING STEP at 153.6 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Docking at robot 2's back face -> Recover"), std::string::npos) << r.out;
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

// A new shape each cycle, as the paper's seed chooses one: seed 4 draws B0,
// then BB00. The JSON names each cycle's shape, the seed-chosen event says
// which the seed chose, every child's MSG-UnDocked freed a face of its
// parent, and the same seed prints the same bytes.
const std::vector<std::string> kTwoShapes = {"simulate", "--shape", "B0,BB00", "--robots", "20", "--seed", "4",
                                             "--cycles", "2", "--time-limit", "3600"};

TEST(SimulateCommand, EachCycleItsOwnShapeFromTheSeededStream) {
  const CommandResult r = run_morphcheck(with(kTwoShapes, {"--json"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["config"]["random_shapes"].get<bool>());
  ASSERT_EQ(j["config"]["shapes"].size(), 2u);
  EXPECT_EQ(j["config"]["shapes"][1]["sequence"], "BB00");
  ASSERT_EQ(j["cycles"].size(), 2u);
  EXPECT_EQ(j["cycles"][0]["shape"], "B0");
  EXPECT_EQ(j["cycles"][1]["shape"], "BB00");
  EXPECT_EQ(j["cycles"][1]["shape_robots"], 3);
  EXPECT_TRUE(j["all_finished"].get<bool>()) << r.out;
  EXPECT_EQ(j["cycles"][0]["undockings"], 2);
  EXPECT_EQ(j["cycles"][1]["undockings"], 3);
  EXPECT_EQ(j["totals"]["undocked_heard"], 1 + 2);  // every child's MSG-UnDocked, through the core
  std::vector<std::string> chosen;
  int undocked = 0;
  for (const json& e : j["events"]) {
    if (e["event"] == "seed-chosen") chosen.push_back(e["shape"]);
    if (e["event"] == "robot-undocked") ++undocked;
  }
  EXPECT_EQ(chosen, (std::vector<std::string>{"B0", "BB00"}));
  EXPECT_EQ(undocked, 5);
  EXPECT_EQ(run_morphcheck(with(kTwoShapes, {"--json"})).out, r.out);
  const CommandResult text = run_morphcheck(kTwoShapes);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("it chose BB00 (3 robots)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("cycle 2 (BB00, 3 robots)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("undocked (0 left in the organism)"), std::string::npos) << text.out;
}

TEST(SimulateCommand, OneShapeMeansTheSameShapeEveryCycle) {
  const CommandResult r = run_morphcheck(
      {"simulate", "--shape", "B0", "--robots", "20", "--seed", "3", "--cycles", "2", "--time-limit", "3600", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_FALSE(j["config"]["random_shapes"].get<bool>());
  ASSERT_EQ(j["cycles"].size(), 2u);
  for (const json& c : j["cycles"]) EXPECT_EQ(c["shape"], "B0");
}

// `random` is the library's shapes the strategy can grow; `random:N` every
// tree of 2..N robots it can grow (3 + 12 for N = 3 minus those that cannot).
TEST(SimulateCommand, RandomShapeSets) {
  const CommandResult lib = run_morphcheck({"simulate", "--shape", "random", "--time-limit", "1", "--json"});
  ASSERT_EQ(lib.exit_code, 0) << lib.err;
  const json l = json::parse(lib.out);
  std::vector<std::string> names;
  for (const json& s : l["config"]["shapes"]) names.push_back(s["name"]);
  EXPECT_NE(std::find(names.begin(), names.end(), "organism2"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "snake"), names.end());
  const CommandResult trees = run_morphcheck({"simulate", "--shape", "random:3", "--time-limit", "1", "--json"});
  ASSERT_EQ(trees.exit_code, 0) << trees.err;
  const json t = json::parse(trees.out);
  EXPECT_GE(t["config"]["shapes"].size(), 10u);
  EXPECT_LE(t["config"]["shapes"].size(), 15u);
  for (const json& s : t["config"]["shapes"]) EXPECT_LE(s["robots"].get<int>(), 3);
}

TEST(SimulateCommand, TheJostleFaultIsTheModelsOnlyAndRefused) {
  const CommandResult r = run_morphcheck({"simulate", "--shape", "B0", "--faults", "stall,jostle"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'jostle' is a fault of the abstract model only"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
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
      {"simulate", "--shape", "random:1"},
      {"simulate", "--shape", "random:9"},
      {"simulate", "--shape", "random:two"},
      {"simulate", "--shape", "B0,,BB00"},
      {"simulate", "--shape", "B0,no-such-shape"},
      {"simulate", "--shape", "B0,organism2", "--robots", "5"},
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

// The page of a protocol run, played by a real headless browser (Debian's
// chromium): the page's script reports how many frames it loaded and that it
// drew, and the legend holds the protocol's state names.
TEST(SimulateCommand, TheAnimationPlaysInAHeadlessBrowser) {
  const auto dir = std::filesystem::temp_directory_path() / "morphcheck-simulate-browser-test";
  std::filesystem::create_directories(dir);
  const std::string page = (dir / "run.html").string();
  const CommandResult r = run_morphcheck(with(kTiny, {"--animate", page}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string chromium = find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "no chromium found: the page was not opened";
  const std::string dom = run_output(chromium_command(chromium, dir, "--dump-dom file://" + page));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex(R"re(<span id="frame-count">(\d+)</span>)re"))) << dom.substr(0, 2000);
  EXPECT_GT(std::stoi(m[1].str()), 10);
  EXPECT_NE(dom.find("data-rendered"), std::string::npos);
  EXPECT_NE(dom.find("InOrganism"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace morphcheck::testing
