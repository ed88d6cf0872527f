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

TEST(ReplayCommand, PaperDeadlockAfterALostDockingReadyIsReproducedOnlyWithTheGiveUpOffAndSaysSo) {
  const std::string t = trace_of({"B0", "--strategy", "single", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off", "--property",
                                  "no-deadlock"},
                                 "f5.json");
  const Replay r = replay(t);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2) << r.err;
  EXPECT_EQ(r.report["format"], "morphcheck-replay");
  EXPECT_EQ(r.report["version"], 2);
  EXPECT_EQ(r.report["outcome"], "reproduced");
  // With the controller's give-up on (as `simulate` runs it), f1 recovers and
  // docks: the deadlock needs the model's Docking, which has no give-up.
  EXPECT_EQ(r.report["verdict"], "reproduced with named settings");
  ASSERT_EQ(r.report["settings"].size(), 1u) << r.report.dump(2);
  EXPECT_EQ(r.report["settings"][0],
            "controller: stuck-docking give-up off (the model's Docking has no give-up)");
  EXPECT_EQ(r.report["attempts"], 4);   // three placements with the give-up on, then the first with it off
  // The configuration: the trace's instance, the seed, the replay's settings.
  const json& c = r.report["configuration"];
  EXPECT_EQ(c["instance"]["sequence"], "B0");
  EXPECT_EQ(c["instance"]["faults"], "ir-loss:docking-ready");
  EXPECT_EQ(c["instance"]["free_robots"], 1);
  EXPECT_EQ(c["seed"], 1);
  EXPECT_DOUBLE_EQ(c["replay"]["max_hold_s"].get<double>(), 0.1);
  EXPECT_NEAR(c["replay"]["deadlock_window_s"].get<double>(), 15.0 + 0.25 / 0.019 + 4.0, 1e-9);
  EXPECT_NE(r.report["verification"].get<std::string>().find("verified"), std::string::npos);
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

TEST(ReplayCommand, AClosedSitesTraceDivergesWhereTheRecruitersTimerRunsOutBeforeTheLock) {
  // RBRR0000: the last robot's approach cell is the power socket. The trace
  // has robot 1's lock close before its T_i runs out; in Box2D the newcomer
  // needs about 12 s to square up and creep in, and the lock 2 s more, and
  // the replay may hold the MSG-InRange that starts T only one IR period.
  const std::string t = trace_of({"RBRR0000", "--strategy", "single", "--property", "no-deadlock"}, "closed.json");
  const Replay r = replay(t);
  ASSERT_EQ(r.exit_code, 1) << r.report.dump(2) << r.err;
  EXPECT_EQ(r.report["outcome"], "not reproduced");
  EXPECT_EQ(r.report["diverged_step"], 11) << r.report.dump(2);
  EXPECT_NE(r.report["physics"].get<std::string>().find("took timer-expired on its back face"), std::string::npos)
      << r.report.dump(2);
  EXPECT_NE(r.report["world_rule"].get<std::string>().find("before the recruiter's T_i (15 s) runs out"),
            std::string::npos)
      << r.report.dump(2);
}

// The `jostle` fault (B0, single entry, K = 2): f2's competition knocks f1,
// in Docking, out of the docking position (step 6), and the lock closes on
// nobody. The replay injects the knock-out as a stall of f1's wheels and
// names it; but f1, flush against the face, drives no more, so its stall
// detector never fires and the lock closes on it: not reproduced at step 6,
// for the jostle. The same for every seed; the same seed, the same run.
TEST(ReplayCommand, AnInjectedJostleIsNamedAndDoesNotStallARobotFlushInDocking) {
  const std::string t = trace_of({"B0", "--strategy", "single", "-k", "2", "--faults", "jostle", "--property",
                                  "no-deadlock"},
                                 "jostle.json");
  const Replay r = replay(t);
  ASSERT_EQ(r.exit_code, 1) << r.report.dump(2) << r.err;
  EXPECT_EQ(r.report["verdict"], "not reproduced");
  EXPECT_EQ(r.report["diverged_step"], 6);
  EXPECT_EQ(r.report["settings"],
            json::array({"fault injected: jostle, f1 knocked out of the docking position as a stall (step 6)"}));
  const std::string physics = r.report["physics"];
  EXPECT_NE(physics.find("f1 took lock-sensed instead"), std::string::npos) << physics;
  EXPECT_NE(physics.find("the jostle was injected as a stall of f1's wheels at robot 0's back face"), std::string::npos)
      << physics;
  EXPECT_EQ(r.report["world_rule"].get<std::string>().rfind("jostling", 0), 0u) << r.report["world_rule"];
  const Replay again = replay(t);
  EXPECT_EQ(again.report["trajectory_hash"], r.report["trajectory_hash"]);
  EXPECT_EQ(again.report["physics"], r.report["physics"]);
  for (const char* seed : {"2", "3"}) {
    const Replay other = replay(t, {"--seed", seed});
    EXPECT_EQ(other.report["verdict"], "not reproduced") << seed;
    EXPECT_EQ(other.report["diverged_step"], 6) << seed;
  }
}

TEST(ReplayCommand, TheSameTraceAndSeedGiveTheSameOutcomeAndTrajectory) {
  const std::string t = trace_of({"B0", "--strategy", "single", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off", "--property",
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

TEST(ReplayCommand, ATraceEditedToBeInvalidIsRefusedAsTraceRefusesIt) {
  const std::string t = trace_of({"B0", "--strategy", "single", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off", "--property",
                                  "no-deadlock"},
                                 "edited.json");
  json trace = json::parse(read_text(t));
  // Without the loss the run is not one of the model's: MSG-DockingReady arrives.
  trace["configuration"]["faults"] = "none";
  const std::filesystem::path no_loss = scratch("edited-faults.json");
  write_text(no_loss, trace.dump(2));
  const CommandResult a = run_morphcheck({"replay", no_loss.string()});
  EXPECT_EQ(a.exit_code, 2) << a.out << a.err;
  EXPECT_NE(a.err.find("edited-faults.json"), std::string::npos) << a.err;
  EXPECT_TRUE(a.out.empty()) << a.out;
  EXPECT_EQ(run_morphcheck({"trace", no_loss.string()}).exit_code, 2);
  // A property the end does not violate.
  trace = json::parse(read_text(t));
  trace["configuration"]["property"] = "no-overlap";
  const std::filesystem::path other = scratch("edited-property.json");
  write_text(other, trace.dump(2));
  const CommandResult b = run_morphcheck({"replay", other.string()});
  EXPECT_EQ(b.exit_code, 2) << b.out << b.err;
  EXPECT_NE(b.err.find("edited-property.json"), std::string::npos) << b.err;
  EXPECT_TRUE(b.out.empty()) << b.out;
}

TEST(ReplayCommand, ABeaconLeftOnIsSeenLitOnTheFilledFace) {
  // The planted bug: the recruiter never switches its beacon off after the lock.
  const std::string t = trace_of({"B0", "--strategy", "single", "--mutant", "beacon-stays-on", "--property",
                                  "beacon-discipline"},
                                 "beacon.json");
  const Replay r = replay(t);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2) << r.err;
  EXPECT_EQ(r.report["verdict"], "reproduced");
  EXPECT_EQ(r.report["monitor"], "robot 0's back face has its beacon lit 0.3 s after f1 locked on it");
  // The same trace without the bug is no run of its model.
  json edited = json::parse(read_text(t));
  edited["configuration"]["mutation"] = "none";
  const std::filesystem::path fixed = scratch("beacon-fixed.json");
  write_text(fixed, edited.dump(2));
  EXPECT_EQ(run_morphcheck({"replay", fixed.string()}).exit_code, 2);
}

TEST(ReplayCommand, ATwoFreeRobotDeadlockIsReproducedWithBothRobotsPlayingTheirParts) {
  // B0L0, K = 2: f1 and f2 dock at robot 0's back and left faces, one dies
  // on the way, and the shape is never finished. Every rule it takes is one
  // physics takes: recruitment, alignment, locks, a death.
  const std::string t = trace_of({"B0L0", "--strategy", "single", "-k", "2", "--no-jostling", "--faults", "death",
                                  "--property", "no-deadlock"},
                                 "k2.json");
  const json trace = json::parse(read_text(t));
  bool f2_steps = false;
  for (const json& step : trace["steps"]) f2_steps = f2_steps || step["robot"] == "f2";
  ASSERT_TRUE(f2_steps) << trace.dump(2);
  const Replay r = replay(t);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2) << r.err;
  EXPECT_EQ(r.report["verdict"], "reproduced");
  EXPECT_TRUE(r.report["settings"].empty());
  EXPECT_EQ(r.report["steps_followed"], r.report["steps"]);
  EXPECT_NE(r.report["monitor"].get<std::string>().find("deadlock: no protocol progress"), std::string::npos);
  EXPECT_EQ(r.report["configuration"]["instance"]["free_robots"], 2);
}

TEST(ReplayCommand, AWrongIdIsReadFromTheRobotTheWeldsPutAtTheNode) {
  // The planted bug: a newcomer takes the ID one past the count it was handed.
  const std::string t = trace_of({"BB00", "--strategy", "single", "--mutant", "id-off-by-one", "--property",
                                  "shape-correct"},
                                 "id.json");
  const Replay r = replay(t);
  ASSERT_EQ(r.exit_code, 0) << r.report.dump(2) << r.err;
  EXPECT_EQ(r.report["verdict"], "reproduced");
  EXPECT_EQ(r.report["monitor"], "1, welded as node 1, holds ID 2");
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
  const std::string t = trace_of({"B0", "--strategy", "single", "--no-socket", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off",
                                  "--property", "no-deadlock"},
                                 "nosocket.json");
  const Replay r = replay(t);
  EXPECT_EQ(r.exit_code, 3) << r.report.dump(2);
  EXPECT_EQ(r.report["outcome"], "error");
  EXPECT_NE(r.report["error"].get<std::string>().find("socket"), std::string::npos);
}

TEST(ReplayCommand, TheAnimationMarksTheTracesStepsAndTheLostMessage) {
  const std::string t = trace_of({"B0", "--strategy", "single", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off", "--property",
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
  // The page states the outcome and when the property failed, opens there,
  // and shows the trace's message sequence chart (issue 29).
  EXPECT_NE(html.find("<h2 id=\"outcome\">reproduced with named settings</h2>"), std::string::npos);
  EXPECT_NE(html.find("<li>no-deadlock failed at "), std::string::npos);
  EXPECT_NE(html.find("\"focus_label\":\"no-deadlock fails\""), std::string::npos);
  EXPECT_NE(html.find("class=\"message-sequence-chart\""), std::string::npos);
  // The frames are those of the one run reported: time only grows.
  EXPECT_EQ(html.find("{\"t\":0.0,", html.find("{\"t\":0.0,") + 1), std::string::npos);
}

TEST(ReplayCommand, CheckAndSweepReplayEachCounterexampleAndReportTheRate) {
  const CommandResult c = run_morphcheck({"check", "B0", "--strategy", "single", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off",
                                          "--property", "no-deadlock", "--replay", "-q"});
  EXPECT_EQ(c.exit_code, 1) << c.err;  // the verdict's exit code, unchanged
  EXPECT_NE(c.out.find("replay of no-deadlock: reproduced with named settings at"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("replay: 0 of 1 counterexamples reproduced (0%), 1 more with named settings"), std::string::npos)
      << c.out;

  const CommandResult s = run_morphcheck({"sweep", "--max-robots", "2", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off",
                                          "--strategy", "single", "--replay", "--json", "-q"});
  EXPECT_EQ(s.exit_code, 1) << s.err;
  const json j = json::parse(s.out);
  ASSERT_TRUE(j.contains("replay")) << s.out;
  EXPECT_GE(j["replay"]["replayed"].get<int>(), 1);
  EXPECT_EQ(j["replay"]["reproduced_with_named_settings"], j["replay"]["replayed"]) << j["replay"].dump(2);
  EXPECT_EQ(j["replay"]["rate"], 0.0);
  for (const json& o : j["replay"]["outcomes"]) EXPECT_TRUE(o.contains("configuration")) << o.dump(2);
}

TEST(ReplayCommand, SweepOutcomesComeInOneOrderForAnyJobs) {
  auto outcomes = [](const char* jobs) {
    const CommandResult s = run_morphcheck({"sweep", "--max-robots", "2", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off", "--faults",
                                            "death", "--replay", "--json", "-q", "-j", jobs});
    EXPECT_EQ(s.exit_code, 1) << s.err;
    return json::parse(s.out)["replay"]["outcomes"];
  };
  const json one = outcomes("1");
  EXPECT_GE(one.size(), 4u);
  EXPECT_EQ(one, outcomes("2"));
}

}  // namespace
}  // namespace morphcheck::testing
