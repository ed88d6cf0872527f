// `morphcheck trace` on hand-edited and hostile files (issue 10, items 3, 4
// and 8): every number is an integer in its range, every word is known,
// every error names the file and the JSON path, and nothing printed can
// hang, explode or drive the terminal.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "morphcheck/reports/trace.hpp"
#include "run_command.hpp"
#include "test_files.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;

/// A real trace, written once by `check` (B0 with lossy IR deadlocks
/// without the stuck-docking give-up).
const json& base_trace() {
  static const json doc = [] {
    const auto file = scratch("base.json");
    const CommandResult r = run_morphcheck(
        {"check", "B0", "--faults", "ir-loss", "--docking-give-up", "off", "-q", "--trace", file.string()});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    return json::parse(read_text(file));
  }();
  return doc;
}

/// Runs `trace` on the text; returns the result. Edited traces are no runs
/// of their model: `verify` false prints them (--no-verify), to test the
/// printing of what the reader accepts.
CommandResult trace_text(const std::string& text, bool verify = true, const std::string& name = "t.json") {
  const auto file = scratch(name);
  write_text(file, text);
  if (!verify) return run_morphcheck({"trace", "--no-verify", file.string()});
  return run_morphcheck({"trace", file.string()});
}

/// Expects exit 2 and exactly "FILE: error: MESSAGE".
void expect_error(const json& doc, const std::string& message) {
  const auto file = scratch("bad.json");
  write_text(file, doc.dump());
  const CommandResult r = run_morphcheck({"trace", file.string()});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(r.err, file.string() + ": error: " + message + "\n");
  EXPECT_EQ(r.out, "");
}

json edited(const std::string& pointer, const json& value) {
  json doc = base_trace();
  doc[json::json_pointer(pointer)] = value;
  return doc;
}

TEST(TraceReader, TheWrittenTraceIsVersion4WithWorldGiveUpAndInputs) {
  const json& doc = base_trace();
  EXPECT_EQ(doc["version"], 4);
  EXPECT_EQ(doc["configuration"]["docking_give_up"], "off");
  EXPECT_TRUE(doc["configuration"]["world"].is_string());
  for (const json& step : doc["steps"]) EXPECT_TRUE(step["inputs"].is_array()) << step;
  const CommandResult r = trace_text(doc.dump());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("violation: no transition is enabled"), std::string::npos) << r.out;
}

TEST(TraceReader, VersionMustBeAnIntegerFromOneToFour) {
  const std::string v = "trace version ";
  expect_error(edited("/version", 1099511627777ULL), v + "1099511627777 is not supported: expected 1 to 4");
  expect_error(edited("/version", 4294967297ULL), v + "4294967297 is not supported: expected 1 to 4");
  expect_error(edited("/version", -1), v + "-1 is not supported: expected 1 to 4");
  expect_error(edited("/version", true), "/version: expected an integer, got true");
  expect_error(edited("/version", 1.5), "/version: expected an integer, got 1.5");
  expect_error(edited("/version", 1e29), "/version: expected an integer, got 1e+29");
  expect_error(edited("/version", "1"), "/version: expected an integer, got \"1\"");
}

TEST(TraceReader, ANumberNoDoubleHoldsIsAnErrorWithTheFileName) {
  std::string text = base_trace().dump();
  text.replace(text.find("\"version\":4"), 11, "\"version\":1e400");
  const auto file = scratch("huge.json");
  write_text(file, text);
  const CommandResult r = run_morphcheck({"trace", file.string()});
  EXPECT_EQ(r.exit_code, 2);
  const std::size_t column = text.find("1e400") + 1;
  EXPECT_EQ(r.err, file.string() + ":1:" + std::to_string(column) +
                       ": error: not valid JSON: [json.exception.out_of_range.406] number overflow parsing '1e400'\n");
}

TEST(TraceReader, AVersion2TraceWithJostlingIsReadWithTheJostleFault) {
  // Version 2 was written by a model whose `jostling` also knocked robots
  // out of Docking: the phantom lock (organism 2, single entry, K = 2)
  // then needed no fault. Read as version 2, it is a run of the model with
  // the fault `jostle`, and verifies.
  const auto file = scratch("phantom.json");
  const CommandResult found = run_morphcheck({"check", "organism2", "--strategy", "single", "-k", "2", "--faults", "jostle",
                                              "--property", "lock-on-sender", "-q", "--trace", file.string()});
  ASSERT_EQ(found.exit_code, 1) << found.err;
  json doc = json::parse(read_text(file));
  EXPECT_EQ(doc["configuration"]["faults"], "jostle");
  doc["version"] = 2;
  doc["configuration"]["faults"] = "none";
  const CommandResult old = trace_text(doc.dump(), true, "phantom-v2.json");
  EXPECT_EQ(old.exit_code, 0) << old.err;
  EXPECT_NE(old.out.find("jostle"), std::string::npos) << old.out;
  doc["version"] = 3;  // the same steps are no run of today's fault-free model
  EXPECT_EQ(trace_text(doc.dump(), true, "phantom-v3.json").exit_code, 2);
}

TEST(TraceReader, AVersion3TraceIsReadWithTheGiveUpOff) {
  // Versions 1 to 3 were written by a model whose Docking had no give-up:
  // F5, B0's lost MSG-DockingReady, deadlocks there and verifies as such.
  const auto file = scratch("f5.json");
  const CommandResult found = run_morphcheck({"check", "B0", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off",
                                              "--property", "no-deadlock", "-q", "--trace", file.string()});
  ASSERT_EQ(found.exit_code, 1) << found.err;
  json doc = json::parse(read_text(file));
  doc["version"] = 3;
  doc["configuration"].erase("docking_give_up");
  const CommandResult old = trace_text(doc.dump(), true, "f5-v3.json");
  EXPECT_EQ(old.exit_code, 0) << old.err;
  // The same steps under today's default: the robot may give up, so the last state is no deadlock.
  doc["version"] = 4;
  doc["configuration"]["docking_give_up"] = "after-delivery";
  EXPECT_EQ(trace_text(doc.dump(), true, "f5-v4.json").exit_code, 2);
  doc["configuration"]["docking_give_up"] = "sometimes";
  expect_error(doc, "/configuration/docking_give_up: unknown word \"sometimes\": expected one of \"off\", "
                   "\"after-delivery\", \"any-time\"");
}

TEST(TraceReader, EveryIntegerIsCheckedWithItsPath) {
  expect_error(edited("/steps/3/index", 1.5), "/steps/3/index: expected an integer from 0 to 2147483647, got 1.5");
  expect_error(edited("/steps/3/index", -3), "/steps/3/index: expected an integer from 0 to 2147483647, got -3");
  expect_error(edited("/steps/3/index", 4), "/steps/3/index: expected 3 (steps are numbered from 0, in order), got 4");
  expect_error(edited("/steps/0/index", 4294967296LL),
               "/steps/0/index: expected an integer from 0 to 2147483647, got 4294967296");
  expect_error(edited("/configuration/free_robots", -7),
               "/configuration/free_robots: expected an integer from 1 to 2147483647, got -7");
  expect_error(edited("/configuration/free_robots", 0),
               "/configuration/free_robots: expected an integer from 1 to 2147483647, got 0");
  expect_error(edited("/initial_cells/0/x", 2147483648LL),
               "/initial_cells/0/x: expected an integer from -2147483648 to 2147483647, got 2147483648");
  expect_error(edited("/initial_cells/0/y", true),
               "/initial_cells/0/y: expected an integer from -2147483648 to 2147483647, got true");
  expect_error(edited("/steps/1/messages/0/delivered", 1), "/steps/1/messages/0/delivered: expected true or false, got 1");
}

TEST(TraceReader, StructureIsChecked) {
  expect_error(edited("/steps", nullptr), "/steps: expected an array, got null");
  expect_error(edited("/steps/2", "step"), "/steps/2: expected an object, got \"step\"");
  expect_error(edited("/configuration", json::array()), "/configuration: expected an object, got []");
  json no_robot = base_trace();
  no_robot["steps"][1].erase("robot");
  expect_error(no_robot, "/steps/1: missing \"robot\"");
  const auto steps = static_cast<long long>(base_trace()["steps"].size());
  expect_error(edited("/loop_start", 999),
               "/loop_start: expected an integer from 0 to " + std::to_string(steps - 1) + ", got 999");
  expect_error(edited("/loop_start", -1),
               "/loop_start: expected an integer from 0 to " + std::to_string(steps - 1) + ", got -1");
  json v2 = base_trace();
  v2["steps"][0].erase("inputs");
  expect_error(v2, "/steps/0: missing \"inputs\"");
  expect_error(edited("/steps/0/inputs", json::array({json{{"robot", "0"}, {"event", "e"}, {"face", "top"}, {"after", "x"}}})),
               "/steps/0/inputs/0/face: unknown word \"top\": expected one of \"\", \"front\", \"back\", \"left\", \"right\"");
  expect_error(edited("/steps/0/inputs", json::array({json{{"robot", "0"}, {"event", "e"}, {"face", ""}, {"after", "x"},
                                                           {"count", -2}}})),
               "/steps/0/inputs/0/count: expected an integer from 0 to 2147483647, got -2");
}

TEST(TraceReader, UnknownWordsAreRefused) {
  expect_error(edited("/configuration/strategy", "sneaky"),
               "/configuration/strategy: unknown word \"sneaky\": expected one of \"single\", \"multiple\"");
  expect_error(edited("/configuration/variant", "magic"),
               "/configuration/variant: unknown word \"magic\": expected one of \"paper\", \"hardened\"");
  expect_error(edited("/configuration/world", "flat"),
               "/configuration/world: unknown word \"flat\": expected one of \"exclusive\", \"permissive\"");
  expect_error(edited("/configuration/property", "no-teleport"),
               "/configuration/property: unknown word \"no-teleport\": expected one of \"no-double-docking\", "
               "\"no-overlap\", \"lock-on-sender\", \"shape-correct\", \"beacon-discipline\", \"no-deadlock\", "
               "\"always-assemblable\", \"eventually-assembled\"");
  expect_error(edited("/initial_cells/0/heading", "up"),
               "/initial_cells/0/heading: unknown word \"up\": expected one of \"N\", \"E\", \"S\", \"W\"");
}

TEST(TraceReader, Version1FilesAreStillReadAsThePermissiveWorld) {
  json v1 = base_trace();
  v1["version"] = 1;
  v1["configuration"].erase("world");
  for (json& step : v1["steps"]) step.erase("inputs");
  const reports::Trace t = reports::trace_from_json(v1.dump(), "v1.json");
  EXPECT_EQ(t.config.world, "permissive");
  EXPECT_EQ(trace_text(v1.dump(), false).exit_code, 0);
  // Verified as a run of the permissive world, without inputs to compare:
  // with one robot, B0's deadlock is the same in both worlds.
  const CommandResult verified = trace_text(v1.dump());
  EXPECT_EQ(verified.exit_code, 0) << verified.err;
  EXPECT_NE(verified.out.find("\nverified: "), std::string::npos) << verified.out;
  json v2 = base_trace();
  v2["configuration"].erase("world");
  expect_error(v2, "/configuration: missing \"world\"");
}

TEST(TraceReader, InputsRoundTrip) {
  reports::Trace t = reports::trace_from_json(base_trace().dump(), "base.json");
  ASSERT_FALSE(t.steps.empty());
  t.config.world = "permissive";
  t.steps[0].inputs = {{"f1", "heard-in-range", "right", false, 3, std::nullopt, "Alignment"},
                       {"2", "organism-info", "", true, std::nullopt, std::string("BB0R00"), "InOrganism"}};
  const reports::Trace back = reports::trace_from_json(reports::trace_to_json(t), "round.json");
  EXPECT_EQ(back.config.world, "permissive");
  ASSERT_EQ(back.steps[0].inputs.size(), 2u);
  const reports::TraceInput& a = back.steps[0].inputs[0];
  EXPECT_EQ(a.robot, "f1");
  EXPECT_EQ(a.event, "heard-in-range");
  EXPECT_EQ(a.face, "right");
  EXPECT_FALSE(a.in_position);
  EXPECT_EQ(a.count, 3);
  EXPECT_FALSE(a.sequence);
  EXPECT_EQ(a.after, "Alignment");
  const reports::TraceInput& b = back.steps[0].inputs[1];
  EXPECT_EQ(b.sequence, "BB0R00");
  EXPECT_FALSE(b.count);
  EXPECT_TRUE(b.in_position);
}

TEST(TraceReader, CraftedCoordinatesAreNotDrawn) {
  for (const long long x : {2147483647LL, -2147483648LL, 3000LL}) {
    json doc = edited("/initial_cells/0/x", x);
    doc["initial_cells"][0]["y"] = x;
    const CommandResult r = trace_text(doc.dump(), false);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_LT(r.out.size(), 4000u);
    EXPECT_NE(r.out.find("    (not drawn: the cells span "), std::string::npos) << r.out;
  }
  json doc = edited("/initial_cells/0/x", 3000);
  doc["initial_cells"][0]["y"] = 3000;
  EXPECT_NE(trace_text(doc.dump(), false).out.find("    (not drawn: the cells span 3001 x 3000 squares; 1 robot cover at most 3 x 3)\n"),
            std::string::npos);
  // Verified, the seed is not where the model has it: refused, not drawn.
  const CommandResult verified = trace_text(doc.dump());
  EXPECT_EQ(verified.exit_code, 2);
  EXPECT_EQ(verified.out, "");
  EXPECT_NE(verified.err.find("/initial_cells: the initial organism: expected 0 at (0, 0) facing N, found 0 at (3000, 3000) facing N"),
            std::string::npos) << verified.err;
}

TEST(TraceReader, ControlBytesAreEscapedWhenPrinted) {
  json doc = edited("/steps/0/event", "beep\x1b[2J\r\x07 done");
  doc["steps"][0]["robot"] = std::string("r\0x", 3);
  doc["violation"] = "\x1b]0;title\x07";
  const CommandResult r = trace_text(doc.dump(), false);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos);
  EXPECT_EQ(r.out.find('\r'), std::string::npos);
  EXPECT_EQ(r.out.find('\0'), std::string::npos);
  EXPECT_NE(r.out.find("beep\\x1b[2J\\x0d\\x07 done"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("r\\x00x"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("violation: \\x1b]0;title\\x07\n"), std::string::npos) << r.out;
  // Verified, the edited step is refused, and the message is escaped too.
  const CommandResult v = trace_text(doc.dump());
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_NE(v.err.find("/steps/0: step 0 is not a transition of the model from the initial state: robot \"r\\x00x\" has no step there"),
            std::string::npos) << v.err;
  EXPECT_EQ(v.err.find('\x1b'), std::string::npos);
}

TEST(TraceReader, ControlBytesInErrorsAreEscaped) {
  const CommandResult r = trace_text(edited("/configuration/strategy", std::string("a\0\x1b", 3)).dump());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown word \"a\\u0000\\u001b\""), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos);
}

TEST(TraceReader, NoVerifyPrintsWithoutCheckingTheModel) {
  const auto file = scratch("nv.json");
  write_text(file, edited("/steps/1/after", "Teleported").dump());
  const CommandResult r = run_morphcheck({"trace", "--no-verify", file.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Teleported"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("verified"), std::string::npos) << r.out;
  EXPECT_EQ(run_morphcheck({"trace", file.string()}).exit_code, 2);
}

}  // namespace
}  // namespace morphcheck::testing
