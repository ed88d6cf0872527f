// `morphcheck replay` (issue 9), run as a user would: traces written by the
// checker (`check --trace`), replayed with the real controller in Box2D.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "test_files.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;

// A counterexample written by the checker; the check must find one (exit 1).
std::string trace_of(const std::vector<std::string>& check_args, const std::string& name) {
  const std::filesystem::path file = scratch(name);
  std::vector<std::string> args{"check"};
  args.insert(args.end(), check_args.begin(), check_args.end());
  for (const char* a : {"--trace", "", "-q"}) args.emplace_back(a);
  args[args.size() - 2] = file.string();
  const CommandResult r = run_morphcheck(args);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(std::filesystem::exists(file)) << r.out << r.err;
  return file.string();
}

struct Replay {
  int exit_code = -1;
  json report;
  std::string err;
};

Replay replay(const std::string& trace, std::vector<std::string> more = {}) {
  std::vector<std::string> args{"replay", trace, "--json"};
  args.insert(args.end(), more.begin(), more.end());
  const CommandResult r = run_morphcheck(args);
  Replay out;
  out.exit_code = r.exit_code;
  out.err = r.err;
  if (!r.out.empty()) out.report = json::parse(r.out);
  return out;
}

TEST(ReplayCommand, PaperDeadlockAfterALostDockingReadyIsReproduced) {
  const std::string t = trace_of({"B0", "--strategy", "single", "--faults", "ir-loss:docking-ready", "--property",
                                  "no-deadlock"},
                                 "f5.json");
  const Replay r = replay(t);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2) << r.err;
  EXPECT_EQ(r.report["format"], "morphcheck-replay");
  EXPECT_EQ(r.report["version"], 1);
  EXPECT_EQ(r.report["outcome"], "reproduced");
  EXPECT_EQ(r.report["property"], "no-deadlock");
  EXPECT_TRUE(r.report["failed_at_s"].is_number());
  EXPECT_NE(r.report["monitor"].get<std::string>().find("deadlock"), std::string::npos);
  EXPECT_EQ(r.report["steps_followed"], r.report["steps"]);
  // The channel lost the one MSG-DockingReady the trace loses, and nothing else.
  ASSERT_EQ(r.report["losses"].size(), 1u);
  EXPECT_EQ(r.report["losses"][0]["kind"], "MSG-DockingReady");
  EXPECT_EQ(r.report["losses"][0]["sender"], "f1");
  EXPECT_TRUE(r.report["losses"][0]["struck"].get<bool>());
}

TEST(ReplayCommand, PermissiveDoubleDockingIsRuledOutByOcclusion) {
  const std::string t = trace_of({"organism2", "--strategy", "single", "--world", "permissive", "-k", "2",
                                  "--property", "no-double-docking"},
                                 "dd.json");
  const Replay r = replay(t);
  ASSERT_EQ(r.exit_code, 1) << r.report.dump(2) << r.err;
  EXPECT_EQ(r.report["outcome"], "not reproduced");
  EXPECT_EQ(r.report["world"], "permissive");
  EXPECT_TRUE(r.report["diverged_step"].is_number());
  EXPECT_NE(r.report["physics"].get<std::string>().find("occluded by f1 at the docking position"), std::string::npos)
      << r.report.dump(2);
  EXPECT_NE(r.report["world_rule"].get<std::string>().find("occlusion"), std::string::npos) << r.report.dump(2);
}

TEST(ReplayCommand, PhantomLockIsReproducedOrTheDivergenceIsNamed) {
  const std::string t =
      trace_of({"organism2", "--strategy", "single", "-k", "2", "--faults", "jostle", "--property", "lock-on-sender"},
               "phantom.json");
  const Replay r = replay(t);
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.report.dump(2) << r.err;
  if (r.exit_code == 0) {
    EXPECT_EQ(r.report["outcome"], "reproduced");
    EXPECT_TRUE(r.report["failed_at_s"].is_number());
  } else {
    EXPECT_EQ(r.report["outcome"], "not reproduced");
    EXPECT_TRUE(r.report["diverged_step"].is_number());
    EXPECT_FALSE(r.report["expected"].get<std::string>().empty());
    EXPECT_FALSE(r.report["physics"].get<std::string>().empty());
    EXPECT_FALSE(r.report["world_rule"].get<std::string>().empty());
  }
}

TEST(ReplayCommand, AClosedSiteIsReproducedAsADeadlockAtThatSite) {
  // RBRR0000: the last robot's approach cell is the power socket.
  const std::string t = trace_of({"RBRR0000", "--strategy", "single", "--property", "no-deadlock"}, "closed.json");
  const Replay r = replay(t);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2) << r.err;
  EXPECT_EQ(r.report["outcome"], "reproduced");
  const std::string monitor = r.report["monitor"];
  EXPECT_NE(monitor.find("deadlock"), std::string::npos) << monitor;
  EXPECT_NE(monitor.find("robot 3's"), std::string::npos) << monitor;
}

TEST(ReplayCommand, TheSameTraceAndSeedGiveTheSameOutcomeAndTrajectory) {
  const std::string t = trace_of({"B0", "--strategy", "single", "--faults", "ir-loss:docking-ready", "--property",
                                  "no-deadlock"},
                                 "same.json");
  const Replay a = replay(t, {"--seed", "7"});
  const Replay b = replay(t, {"--seed", "7"});
  ASSERT_EQ(a.exit_code, b.exit_code);
  EXPECT_EQ(a.report["outcome"], b.report["outcome"]);
  EXPECT_EQ(a.report["trajectory_hash"], b.report["trajectory_hash"]);
  EXPECT_EQ(a.report, b.report);
  const Replay c = replay(t, {"--seed", "8"});
  EXPECT_NE(a.report["trajectory_hash"], c.report["trajectory_hash"]);
}

TEST(ReplayCommand, BadInputExitsTwoWithWhereAndWhat) {
  const std::filesystem::path bad = scratch("bad-trace.json");
  write_text(bad, "{\"format\": \"morphcheck-trace\", \"version\": 2,");
  const CommandResult r = run_morphcheck({"replay", bad.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad-trace.json"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(run_morphcheck({"replay", scratch("missing.json").string()}).exit_code, 2);
}

TEST(ReplayCommand, AScenarioItCannotBuildIsAnErrorExitThree) {
  // Without the socket the replay has no seed to start from: nothing claimed.
  const std::string t = trace_of({"B0", "--strategy", "single", "--no-socket", "--faults", "ir-loss:docking-ready",
                                  "--property", "no-deadlock"},
                                 "nosocket.json");
  const Replay r = replay(t);
  EXPECT_EQ(r.exit_code, 3) << r.report.dump(2);
  EXPECT_EQ(r.report["outcome"], "error");
  EXPECT_NE(r.report["error"].get<std::string>().find("socket"), std::string::npos);
}

TEST(ReplayCommand, TheAnimationMarksTheTracesStepsAndTheLostMessage) {
  const std::string t = trace_of({"B0", "--strategy", "single", "--faults", "ir-loss:docking-ready", "--property",
                                  "no-deadlock"},
                                 "anim.json");
  const std::filesystem::path page = scratch("replay.html");
  const CommandResult r = run_morphcheck({"replay", t, "--animate", page.string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string html = read_text(page);
  EXPECT_NE(html.find("\"marks\":[{"), std::string::npos);
  EXPECT_NE(html.find("step 3: f1 Alignment -> Docking"), std::string::npos);
  EXPECT_NE(html.find("\"loss\":true"), std::string::npos);
  EXPECT_NE(html.find("lost (step 3): MSG-DockingReady f1 -> 0"), std::string::npos);
  EXPECT_NE(r.out.find("reproduced"), std::string::npos) << r.out;
}

TEST(ReplayCommand, CheckAndSweepReplayEachCounterexampleAndReportTheRate) {
  const CommandResult c = run_morphcheck({"check", "B0", "--strategy", "single", "--faults", "ir-loss:docking-ready",
                                          "--property", "no-deadlock", "--replay", "-q"});
  EXPECT_EQ(c.exit_code, 1) << c.err;  // the verdict's exit code, unchanged
  EXPECT_NE(c.out.find("replay of no-deadlock: reproduced at"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("replay: 1 of 1 counterexamples reproduced (100%)"), std::string::npos) << c.out;

  const CommandResult s = run_morphcheck({"sweep", "--max-robots", "2", "--faults", "ir-loss:docking-ready",
                                          "--strategy", "single", "--replay", "--json", "-q"});
  EXPECT_EQ(s.exit_code, 1) << s.err;
  const json j = json::parse(s.out);
  ASSERT_TRUE(j.contains("replay")) << s.out;
  EXPECT_GE(j["replay"]["replayed"].get<int>(), 1);
  EXPECT_EQ(j["replay"]["reproduced"], j["replay"]["replayed"]) << j["replay"].dump(2);
  EXPECT_EQ(j["replay"]["rate"], 1.0);
}

}  // namespace
}  // namespace morphcheck::testing
