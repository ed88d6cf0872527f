// `morphcheck trace FILE` checks the trace against the model it names
// (issue 10, item 5): every trace `check --trace` writes verifies, and each
// kind of inconsistent trace of the issue is refused with exit 2, nothing
// on stdout, and a message naming where the file goes wrong.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "run_command.hpp"
#include "test_files.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;

/// Runs `check` with `args` and --trace; returns the trace file written.
std::filesystem::path written_trace(const std::vector<std::string>& args, const std::string& name) {
  const auto file = scratch(name);
  std::vector<std::string> full{"check"};
  full.insert(full.end(), args.begin(), args.end());
  full.insert(full.end(), {"-q", "--trace", file.string()});
  const CommandResult r = run_morphcheck(full);
  EXPECT_EQ(r.exit_code, 1) << "expected a violation: " << r.out << r.err;
  EXPECT_TRUE(std::filesystem::exists(file)) << r.out << r.err;
  return file;
}

TEST(TraceVerifyCli, EveryTraceCheckWritesVerifies) {
  struct Case {
    std::vector<std::string> args;
    std::string property;   // what the trace must be a counterexample to
    bool lasso = false;
  };
  const std::vector<Case> cases{
      // Safety in the permissive world: two robots race for one face.
      {{"organism2", "-k", "2", "--world", "permissive", "--property", "no-double-docking"}, "no-double-docking"},
      {{"organism2", "-k", "2", "--world", "permissive", "--faults", "jostle", "--property", "lock-on-sender"}, "lock-on-sender"},
      // Safety in the exclusive world (the default).
      {{"organism1", "-k", "2", "--faults", "jostle", "--property", "lock-on-sender"}, "lock-on-sender"},
      {{"organism2", "--mutant", "beacon-stays-on", "--property", "beacon-discipline"}, "beacon-discipline"},
      {{"organism2", "-k", "2", "--strategy", "single", "--world", "permissive", "--faults", "jostle", "--property", "no-deadlock"},
       "no-deadlock"},
      // Deadlock: B0 with lossy IR.
      {{"B0", "--faults", "ir-loss", "--docking-give-up", "off"}, "no-deadlock"},
      // A stalled robot that leaves its cell (the configuration says so).
      {{"BL00", "-k", "2", "--faults", "stall", "--stalled-leave-cell", "--property", "no-deadlock"}, "no-deadlock"},
      // Liveness: a weakly fair cycle of stalls, and a shape no longer reachable.
      {{"BL00", "--variant", "hardened", "-k", "2", "--property", "eventually-assembled"}, "eventually-assembled", true},
      {{"B0", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off", "--property", "always-assemblable"}, "always-assemblable"},
  };
  int n = 0;
  for (const Case& c : cases) {
    std::string what;
    for (const auto& a : c.args) what += a + " ";
    SCOPED_TRACE(what);
    const auto file = written_trace(c.args, "written" + std::to_string(n++) + ".json");
    const json doc = json::parse(read_text(file));
    EXPECT_EQ(doc["configuration"]["property"], c.property);
    EXPECT_EQ(doc["loop_start"].is_number_integer(), c.lasso);
    const CommandResult r = run_morphcheck({"trace", file.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_NE(r.out.find("\nverified: "), std::string::npos) << r.out;
  }
}

/// A real trace, written once by `check` (B0 with lossy IR deadlocks).
const json& base_trace() {
  static const json doc = json::parse(read_text(written_trace({"B0", "--faults", "ir-loss", "--docking-give-up", "off"}, "base.json")));
  return doc;
}

/// Expects exit 2, nothing on stdout, and exactly "FILE: error: MESSAGE".
void expect_refused(const json& doc, const std::string& message) {
  const auto file = scratch("bad.json");
  write_text(file, doc.dump());
  const CommandResult r = run_morphcheck({"trace", file.string()});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(r.err, file.string() + ": error: " + message + "\n");
  EXPECT_EQ(r.out, "");
  // --no-verify still prints it: the file is well formed.
  const CommandResult nv = run_morphcheck({"trace", "--no-verify", file.string()});
  EXPECT_EQ(nv.exit_code, 0) << nv.err;
  EXPECT_NE(nv.out.find("\nviolation: "), std::string::npos) << nv.out;
  EXPECT_EQ(nv.out.find("verified"), std::string::npos) << nv.out;
}

json edited(const std::string& pointer, const json& value) {
  json doc = base_trace();
  doc[json::json_pointer(pointer)] = value;
  return doc;
}

std::string step_head(int i) {
  return "/steps/" + std::to_string(i) + ": step " + std::to_string(i) + " is not a transition of the model from " +
         (i == 0 ? std::string("the initial state") : "the state step " + std::to_string(i - 1) + " left");
}

TEST(TraceVerifyCli, TheBaseTraceIsLongEnoughToEdit) {
  ASSERT_GE(base_trace()["steps"].size(), 4u) << base_trace().dump(1);
}

TEST(TraceVerifyCli, AnEditedStateIsRefusedWithTheExpectedAndFoundState) {
  const json& step = base_trace()["steps"][2];
  const std::string robot = step["robot"];
  const std::string after = step["after"];
  expect_refused(edited("/steps/2/after", "Docking"),
                 step_head(2) + ": robot " + robot + "'s state after: expected \"" + after + "\", found \"Docking\"");
  const std::string before = base_trace()["steps"][1]["before"];
  expect_refused(edited("/steps/1/before", "Sleeping"),
                 step_head(1) + ": robot " + std::string(base_trace()["steps"][1]["robot"]) +
                     "'s state before: expected \"" + before + "\", found \"Sleeping\"");
}

TEST(TraceVerifyCli, ARemovedStepIsRefusedAtTheFirstStepThatNoLongerFollows) {
  json doc = base_trace();
  doc["steps"].erase(1);
  for (std::size_t i = 0; i < doc["steps"].size(); ++i) doc["steps"][i]["index"] = i;
  const auto file = scratch("removed.json");
  write_text(file, doc.dump());
  const CommandResult r = run_morphcheck({"trace", file.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(r.err.starts_with(file.string() + ": error: " + step_head(1) + ": ")) << r.err;
  // Without renumbering the reader already refuses the gap.
  json gap = base_trace();
  gap["steps"].erase(1);
  const auto g = scratch("gap.json");
  write_text(g, gap.dump());
  EXPECT_EQ(run_morphcheck({"trace", g.string()}).err,
            g.string() + ": error: /steps/1/index: expected 1 (steps are numbered from 0, in order), got 2\n");
}

TEST(TraceVerifyCli, AnUnknownRobotIsRefused) {
  const json doc = edited("/steps/0/robot", "f9");
  const auto file = scratch("robot.json");
  write_text(file, doc.dump());
  const CommandResult r = run_morphcheck({"trace", file.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(r.err.starts_with(file.string() + ": error: " + step_head(0) +
                                ": robot \"f9\" has no step there; the robots that can move are "))
      << r.err;
}

TEST(TraceVerifyCli, AnotherShapesCellsAreRefused) {
  json doc = base_trace();
  doc["initial_cells"][0]["x"] = 1;
  expect_refused(doc, "/initial_cells: the initial organism: expected 0 at (0, 0) facing N, found 0 at (1, 0) facing N");
  // The cells a step shows after a docking.
  json step_cells = base_trace();
  int docked = -1;
  for (std::size_t i = 0; i < step_cells["steps"].size() && docked < 0; ++i) {
    if (step_cells["steps"][i].contains("cells")) docked = static_cast<int>(i);
  }
  if (docked >= 0) {
    step_cells["steps"][docked]["cells"][0]["y"] = 5;
    const auto file = scratch("cells.json");
    write_text(file, step_cells.dump());
    const CommandResult r = run_morphcheck({"trace", file.string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(step_head(docked) + ": the organism's cells after the step: expected "), std::string::npos) << r.err;
  }
  // A library name whose shape is not the trace's sequence.
  expect_refused(edited("/configuration/shape", "organism2"),
                 "/configuration/sequence: the shape \"organism2\" is \"" +
                     std::string(json::parse(read_text(written_trace({"organism2", "--mutant", "beacon-stays-on",
                                                                      "--property", "beacon-discipline"},
                                                                     "o2.json")))["configuration"]["sequence"]) +
                     "\", the trace has \"" + std::string(base_trace()["configuration"]["sequence"]) + "\"");
}

TEST(TraceVerifyCli, AConfigurationTheModelDoesNotHaveIsRefused) {
  expect_refused(edited("/configuration/faults", "gremlins"), "/configuration/faults: unknown fault 'gremlins': expected none, ir-loss, "
                 "ir-loss:KIND, bus-loss, stall, dock-fail, crosstalk, death or jostle");
  expect_refused(edited("/configuration/mutation", "sneaky"), "/configuration/mutation: unknown mutation \"sneaky\"");
  expect_refused(edited("/configuration/free_robots", 99),
                 "/configuration/free_robots: expected 1 to 8 free robots (what the model can hold), got 99");
  expect_refused(edited("/configuration/node_names", json::array({"0"})),
                 "/configuration/node_names: expected 2 names (one per robot of \"B0\"), got 1");
  expect_refused(edited("/configuration/sequence", "BX"), "/configuration/sequence: not a shape: unknown symbol 'X' at column 2: expected B, L, R or 0");
}

TEST(TraceVerifyCli, AnotherInstanceThanTheOneTheStepsBelongToIsRefused) {
  // Two robots racing for organism 2 under single entry, in the permissive
  // world, with the knock-out of the fault `jostle`, until it deadlocks:
  // ten steps that depend on the strategy, the variant, the world, the
  // faults and K.
  const json race = json::parse(read_text(written_trace(
      {"organism2", "-k", "2", "--strategy", "single", "--world", "permissive", "--faults", "jostle", "--property", "no-deadlock"},
      "race.json")));
  ASSERT_GE(race["steps"].size(), 8u);
  for (const auto& [key, value] : std::vector<std::pair<std::string, json>>{{"strategy", "multiple"},
                                                                            {"variant", "hardened"},
                                                                            {"world", "exclusive"},
                                                                            {"faults", "none"},
                                                                            {"free_robots", 1}}) {
    SCOPED_TRACE(key);
    json doc = race;
    doc["configuration"][key] = value;
    const auto file = scratch("instance.json");
    write_text(file, doc.dump());
    const CommandResult r = run_morphcheck({"trace", file.string()});
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(r.err.starts_with(file.string() + ": error: /steps/")) << r.err;
    EXPECT_NE(r.err.find(" is not a transition of the model from "), std::string::npos) << r.err;
  }
  // The trace names the instance it is a run of: the same steps are a run
  // of the instance with lossy IR too (every message happens to arrive),
  // ending in the same deadlock, so that claim is accepted.
  json lossy = race;
  lossy["configuration"]["faults"] = "ir-loss,jostle";
  const auto file = scratch("lossy.json");
  write_text(file, lossy.dump());
  EXPECT_EQ(run_morphcheck({"trace", file.string()}).exit_code, 0);
}

TEST(TraceVerifyCli, TheEndMustViolateTheNamedProperty) {
  expect_refused(edited("/configuration/property", "no-overlap"),
                 "/configuration/property: the trace does not end in a violation of \"no-overlap\": neither the last "
                 "state nor the last step violates no-overlap");
  json shortened = base_trace();
  shortened["steps"].erase(shortened["steps"].size() - 1);
  const auto file = scratch("short.json");
  write_text(file, shortened.dump());
  const CommandResult r = run_morphcheck({"trace", file.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.err.starts_with(file.string() + ": error: /configuration/property: the trace does not end in a "
                                "violation of \"no-deadlock\": the last state does not violate no-deadlock: "))
      << r.err;
  expect_refused(edited("/loop_start", 0), "/loop_start: a cycle (loop_start 0) is a counterexample to "
                                           "eventually-assembled only, not to \"no-deadlock\": expected null");
  expect_refused(edited("/violation", "it exploded"),
                 "/violation: the reason: expected \"" + std::string(base_trace()["violation"]) +
                     "\", found \"it exploded\"");
}

TEST(TraceVerifyCli, ALassoMustReturnToItsStart) {
  const json lasso = json::parse(read_text(written_trace(
      {"BL00", "--variant", "hardened", "-k", "2", "--property", "eventually-assembled"}, "lasso.json")));
  const int loop = lasso["loop_start"];
  const int steps = static_cast<int>(lasso["steps"].size());
  ASSERT_LT(loop, steps - 1) << "a cycle of at least two steps";
  json moved = lasso;
  moved["loop_start"] = loop + 1;
  const auto file = scratch("moved.json");
  write_text(file, moved.dump());
  const CommandResult r = run_morphcheck({"trace", file.string()});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(r.err, file.string() + ": error: /loop_start: the last step does not return to the state step " +
                       std::to_string(loop + 1) + " starts from, so the steps from " + std::to_string(loop + 1) +
                       " are no cycle\n");
}

TEST(TraceVerifyCli, AlwaysAssemblableSaysUnverifiedAtItsLimit) {
  const auto file = written_trace({"B0", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off", "--property", "always-assemblable"},
                                  "always.json");
  const CommandResult full = run_morphcheck({"trace", file.string()});
  EXPECT_EQ(full.exit_code, 0) << full.err;
  EXPECT_NE(full.out.find("\nverified: "), std::string::npos) << full.out;
  const CommandResult limited = run_morphcheck({"trace", "--verify-max-states", "1", file.string()});
  EXPECT_EQ(limited.exit_code, 3) << limited.err;
  EXPECT_NE(limited.out.find("\nunverified: limit: "), std::string::npos) << limited.out;
  EXPECT_EQ(limited.out.find("\nverified"), std::string::npos) << limited.out;
  EXPECT_EQ(run_morphcheck({"trace", "--verify-max-states", "0", file.string()}).exit_code, 2);
}

/// Expects exit 2, nothing on stdout, and a message that contains `part`.
void expect_refused_with(const json& doc, const std::string& part) {
  const auto file = scratch("bad-part.json");
  write_text(file, doc.dump());
  const CommandResult r = run_morphcheck({"trace", file.string()});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find(file.string() + ": error: " + part), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

// Issue 27, item 15: a liveness trace's sentence is the checker's, word for word.
TEST(TraceVerifyCli, ALivenessSentenceIsCheckedWordForWord) {
  json lasso = json::parse(read_text(written_trace(
      {"BL00", "--variant", "hardened", "-k", "2", "--property", "eventually-assembled"}, "lasso-sentence.json")));
  const int start = lasso["loop_start"];
  const std::size_t cycle = lasso["steps"].size() - static_cast<std::size_t>(start);
  lasso["violation"] = "FORGED";
  expect_refused(lasso, "/violation: the reason: expected \"from step " + std::to_string(start) + " a cycle of " +
                            std::to_string(cycle) + " steps repeats for ever without finishing the shape\" (and its "
                            "fairness clause, if any), found \"FORGED\"");
  json always = json::parse(read_text(written_trace(
      {"B0", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off", "--property", "always-assemblable"}, "always-sentence.json")));
  always["violation"] = "FORGED";
  expect_refused(always, "/violation: the reason: expected \"from the last state of the trace the finished shape can no "
                         "longer be reached\", found \"FORGED\"");
}

TEST(TraceVerifyCli, RobotNamesAndShapeNamesAreThoseOfTheShape) {
  json renamed = base_trace();
  renamed["configuration"]["node_names"][1] = "x";
  expect_refused_with(renamed, "/configuration/node_names/1: robot 1 of \"B0\" is named ");
  json free_name = base_trace();
  free_name["configuration"]["node_names"][1] = "f1";
  expect_refused_with(free_name, "/configuration/node_names/1: \"f1\" is a free robot's name, not an organism robot's");
  expect_refused_with(edited("/configuration/shape", "BL00"), "/configuration/sequence: the shape \"BL00\" is ");
}

}  // namespace
}  // namespace morphcheck::testing
