// `morphcheck check` and `morphcheck trace` from the command line: exit
// codes as a CI gate reads them, the JSON keys tools rely on, error texts.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("morphcheck_test_" + std::to_string(::getpid()) + "_" + name);
}

TEST(CheckCli, AllHoldExitsZero) {
  const auto r = run_morphcheck({"check", "B0", "-q"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("no-deadlock          holds"), std::string::npos) << r.out;
}

TEST(CheckCli, ViolationExitsOne) {
  const auto r = run_morphcheck({"check", "B0", "--faults", "ir-loss", "--docking-give-up", "off", "-q"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("no-deadlock          violated  (counterexample of 4 steps)"), std::string::npos) << r.out;
}

TEST(CheckCli, TheGiveUpIsAnOptionWithItsDefaultInTheReport) {
  // F5: the default give-up recovers a lost MSG-DockingReady; `off` is the paper's FSM.
  const auto on = run_morphcheck({"check", "B0", "--faults", "ir-loss:docking-ready", "-q"});
  EXPECT_EQ(on.exit_code, 0) << on.out;
  EXPECT_NE(on.out.find("no-deadlock          holds"), std::string::npos) << on.out;
  const auto bad = run_morphcheck({"check", "B0", "--docking-give-up", "sometimes", "-q"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("unknown --docking-give-up 'sometimes': expected after-delivery, any-time or off"), std::string::npos)
      << bad.err;
  EXPECT_EQ(bad.out, "");
}

TEST(CheckCli, LimitExitsThreeAndNeverSaysHolds) {
  const auto r = run_morphcheck({"check", "organism2", "--max-states", "50", "-q"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out.find("holds"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("incomplete  (state limit reached)"), std::string::npos) << r.out;
}

TEST(CheckCli, ReductionRefusesLivenessAndSaysSoInJson) {
  // Partial-order reduction (docs/checker.md): safety only.
  const auto live = run_morphcheck({"check", "B0", "--reduction", "por", "--property", "always-assemblable", "-q"});
  EXPECT_EQ(live.exit_code, 2);
  EXPECT_NE(live.err.find("--reduction por preserves the safety properties only"), std::string::npos) << live.err;
  const auto bad = run_morphcheck({"check", "B0", "--reduction", "stubborn", "-q"});
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  const auto r = run_morphcheck({"check", "BL00", "-k", "2", "--faults", "jostle", "--reduction", "por", "--json", "-q"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["reduction"], "por");
  EXPECT_EQ(j["stats"]["states"], 218);
  EXPECT_EQ(j["stats"]["reduced_expansions"].get<int>() + j["stats"]["full_expansions"].get<int>(), 218);
  const auto off = run_morphcheck({"check", "BL00", "-k", "2", "--faults", "jostle", "--json", "-q"});
  EXPECT_EQ(json::parse(off.out)["reduction"], "none");
  const auto text = run_morphcheck({"check", "BL00", "-k", "2", "--faults", "jostle", "--reduction", "por", "-q"});
  EXPECT_NE(text.out.find("a counterexample is a run of the full model, not always the shortest"), std::string::npos) << text.out;
}

TEST(CheckCli, SymmetryReductionSaysWhereItAppliesAndRefusesLiveness) {
  // Mirror symmetry reduction (docs/checker.md): organism 2 is its own mirror image.
  const auto r = run_morphcheck({"check", "organism2", "--reduction", "symmetry", "--json", "-q"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["symmetry"]["reduction"], "mirror");
  EXPECT_EQ(j["stats"]["states"], 5256);  // (10,336 + 176) / 2
  const auto off = run_morphcheck({"check", "organism1", "--reduction", "symmetry", "-q"});
  EXPECT_EQ(off.exit_code, 0) << off.err;
  EXPECT_NE(off.out.find("symmetry reduction: off: the shape BBBB00RBBLB00RB0000000 is not its own mirror image"),
            std::string::npos) << off.out;
  const auto live = run_morphcheck({"check", "organism2", "--reduction", "symmetry", "--property", "always-assemblable", "-q"});
  EXPECT_EQ(live.exit_code, 2);
  EXPECT_NE(live.err.find("--reduction symmetry decides the safety properties only"), std::string::npos) << live.err;
}

TEST(CheckCli, BadInputExitsTwoWithTheReason) {
  auto r = run_morphcheck({"check", "B0", "--faults", "ir-loss,gremlins"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown fault 'gremlins': expected none, ir-loss, ir-loss:KIND, bus-loss, stall, dock-fail, crosstalk, death or jostle"),
            std::string::npos) << r.err;
  r = run_morphcheck({"check", "B0", "--property", "no-teleport"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown property 'no-teleport'"), std::string::npos) << r.err;
  r = run_morphcheck({"check", "BB0", "-q"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unbalanced sequence"), std::string::npos) << r.err;
  r = run_morphcheck({"check", "B0", "--max-memory", "lots"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--max-memory: 'lots' is not a size"), std::string::npos) << r.err;
  r = run_morphcheck({"check", "B0", "--free-robots", "9"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--free-robots must be between 1 and 8, got 9"), std::string::npos) << r.err;
}

TEST(CheckCli, JsonHasTheDocumentedKeys) {
  const auto r =
      run_morphcheck({"check", "B0", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off", "--json", "-q"});
  ASSERT_EQ(r.exit_code, 1);
  const json doc = json::parse(r.out);
  EXPECT_EQ(doc["format"], "morphcheck-check");
  EXPECT_EQ(doc["version"], 1);
  EXPECT_EQ(doc["configuration"]["faults"], "ir-loss:docking-ready");
  EXPECT_EQ(doc["configuration"]["docking_give_up"], "off");
  EXPECT_EQ(doc["configuration"]["free_robots"], 1);
  ASSERT_EQ(doc["verdicts"].size(), 6u);
  EXPECT_EQ(doc["configuration"]["world"], "exclusive");
  for (const json& v : doc["verdicts"]) {
    EXPECT_TRUE(v.contains("property") && v.contains("verdict") && v.contains("trace_length"));
    if (v["property"] == "no-deadlock") {
      EXPECT_EQ(v["verdict"], "violated");
      EXPECT_EQ(v["trace_length"], 6);
    } else {
      EXPECT_EQ(v["verdict"], "holds");
      EXPECT_TRUE(v["trace_length"].is_null());
    }
  }
  for (const char* key : {"states", "transitions", "depth", "seconds", "bytes_per_state"}) {
    EXPECT_TRUE(doc["stats"].contains(key)) << key;
  }
  EXPECT_EQ(doc["stats"]["states"], 15);  // the 12 fault-free states and 3 with the message lost
}

TEST(CheckCli, SaysWhichVerdictsTheWorldMakesTrueByConstruction) {
  // The exclusive world rules out double docking and overlap on B0: the
  // report says so; the permissive world never claims it.
  const auto text = run_morphcheck({"check", "B0", "-q"});
  EXPECT_NE(text.out.find("no-double-docking    holds: by the exclusive world's occupancy\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("no-overlap           holds: by the exclusive world's occupancy\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("lock-on-sender       holds\n"), std::string::npos) << text.out;
  for (const char* world : {"exclusive", "permissive"}) {
    SCOPED_TRACE(world);
    const auto r = run_morphcheck({"check", "B0", "--world", world, "--json", "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json doc = json::parse(r.out);
    for (const json& v : doc["verdicts"]) {
      SCOPED_TRACE(v["property"].get<std::string>());
      const bool claimed = std::string(world) == "exclusive" && (v["property"] == "no-double-docking" || v["property"] == "no-overlap");
      ASSERT_TRUE(v.contains("holds_by"));
      if (claimed) {
        EXPECT_EQ(v["holds_by"], "exclusive-world occupancy");
      } else {
        EXPECT_TRUE(v["holds_by"].is_null());
      }
    }
  }
}

// stats.store says how the visited set kept the states: organism 2 with
// four free robots has 70-bit states (two words), short enough for a key,
// so --store compact keeps them in one compact table per shard; plain
// hashes them (no key); auto below its 1 GiB share stays plain.
TEST(CheckCli, JsonSaysHowTheVisitedSetKeptTheStates) {
  auto store_of = [](const char* store) {
    const auto r = run_morphcheck({"check", "organism2", "-k", "4", "--faults", "ir-loss,jostle", "--max-states", "20000", "-j",
                                   "1", "--json", "-q", "--store", store});
    EXPECT_EQ(r.exit_code, 1) << r.err;  // lock-on-sender violated in 9 steps, before the limit
    const json doc = json::parse(r.out);
    EXPECT_EQ(doc["stats"]["state_words"], 2);
    return doc["stats"]["store"];
  };
  const json compact = store_of("compact");
  EXPECT_EQ(compact["key_bits"], 70);
  EXPECT_EQ(compact["compact_shards"], 64);
  EXPECT_EQ(compact["shards"], 64);
  const json plain = store_of("plain");
  EXPECT_TRUE(plain["key_bits"].is_null());
  EXPECT_EQ(plain["compact_shards"], 0);
  const json automatic = store_of("auto");
  EXPECT_EQ(automatic["key_bits"], 70);
  EXPECT_EQ(automatic["compact_shards"], 0);
}

TEST(CheckCli, TraceFileIsWrittenAndPrinted) {
  const auto file = temp_path("trace.json");
  const auto r = run_morphcheck(
      {"check", "B0", "--faults", "ir-loss:docking-ready", "--docking-give-up", "off", "-q", "--trace", file.string()});
  ASSERT_EQ(r.exit_code, 1) << r.err;
  std::ifstream in(file);
  const json doc = json::parse(in);
  EXPECT_EQ(doc["format"], "morphcheck-trace");
  // 2: configuration.world, steps[].inputs; 3: the fault jostle; 4: configuration.docking_give_up
  EXPECT_EQ(doc["version"], 4);
  EXPECT_EQ(doc["configuration"]["property"], "no-deadlock");
  EXPECT_EQ(doc["steps"].size(), 6u);
  const auto t = run_morphcheck({"trace", file.string()});
  EXPECT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("MSG-DockingReady f1 -> 0  (lost)"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("violation: no transition is enabled and the shape is not finished"), std::string::npos);
  std::filesystem::remove(file);
}

TEST(CheckCli, TraceRejectsAFileOfAnotherVersion) {
  const auto file = temp_path("future.json");
  std::ofstream(file) << R"({"format": "morphcheck-trace", "version": 99, "steps": []})";
  const auto t = run_morphcheck({"trace", file.string()});
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_NE(t.err.find("trace version 99 is not supported: expected 1 to 4"), std::string::npos) << t.err;
  std::ofstream(file) << "{\n  \"format\": \"morphcheck-trace\",\n  \"version\": 1,,\n}";
  const auto bad = run_morphcheck({"trace", file.string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find(file.string() + ":3:"), std::string::npos) << bad.err;
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace morphcheck::testing
