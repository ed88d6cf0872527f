// `morphcheck check --engine z3` from the command line: the statistics line
// says what Z3 did (no state count: Z3 stores no states), and the JSON's
// stats object carries the same figures (docs/z3-engine.md).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <utility>
#include <vector>

#include "run_command.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;

TEST(SymbolicCli, BmcStatisticsLineHasNoStateCount) {
  const auto r = run_morphcheck({"check", "B0", "--engine", "z3", "--depth", "4", "--free-robots", "2",
                                 "--property", "shape-correct", "-q"});
  EXPECT_EQ(r.exit_code, 3) << r.err;  // no violation up to depth 4: never a pass
  EXPECT_NE(r.out.find(", K = 2, faults none\n"), std::string::npos) << r.out;  // BMC is at one K
  EXPECT_NE(r.out.find("shape-correct        no violation up to depth 4"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find(" states,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" guarded commands; BMC at K = 2 unrolled to depth 4, "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Spacer"), std::string::npos) << r.out;
}

TEST(SymbolicCli, AllKStatisticsNameSpacerAndTheCounterexampleSearch) {
  const auto r = run_morphcheck({"check", "B0", "--engine", "z3", "--variant", "paper", "--strategy", "multiple",
                                 "--faults", "jostle", "--property", "lock-on-sender", "-q"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  // The header's K is "any" (the proof is for every K), the counterexample's its own.
  EXPECT_NE(r.out.find("variant paper, world exclusive, K = any, faults jostle\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lock-on-sender       violated  (counterexample of 9 steps)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("; counterexamples at K = 2"), std::string::npos) << r.out;
  // Found by the short search before Spacer, which is then not asked.
  EXPECT_NE(r.out.find("; Spacer: 0 proved, 0 refuted, 0 undecided, deepest level 0, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("; BMC at K = 1..8 unrolled to depth 9, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" s (1 violation Spacer had not refuted); "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find(" states,"), std::string::npos) << r.out;
}

TEST(SymbolicCli, JsonStatsAreZ3s) {
  const auto r = run_morphcheck({"check", "B0", "--engine", "z3", "--variant", "paper", "--strategy", "multiple",
                                 "--faults", "jostle", "--property", "lock-on-sender", "-q", "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const json j = json::parse(r.out);
  const json& s = j.at("stats");
  EXPECT_FALSE(s.contains("states"));
  EXPECT_FALSE(s.contains("transitions"));
  EXPECT_GT(s.at("variables").get<int>(), 0);
  EXPECT_GT(s.at("commands").get<int>(), 0);
  EXPECT_EQ(s.at("spacer").at("refuted"), 0);  // found before Spacer was asked
  EXPECT_EQ(s.at("spacer").at("proved"), 0);
  EXPECT_EQ(s.at("bmc").at("found_without_spacer"), 1);
  EXPECT_EQ(s.at("bmc").at("depth"), 9);
  EXPECT_EQ(s.at("bmc").at("k_min"), 1);
  EXPECT_EQ(s.at("bmc").at("k_max"), 8);
  EXPECT_EQ(j.at("engine").at("trace_k"), 2);
  EXPECT_EQ(j.at("verdicts").at(0).at("trace_length"), 9);
}

TEST(SymbolicCli, SeedStatesSetTheSeedsOfTheAllKProof) {
  // Without seeds Houdini asks Z3 about every candidate; the verdicts are
  // the same (the seeds are a speed-up), the seeds are 0, the rounds more.
  const auto seeded = run_morphcheck({"check", "B0", "--engine", "z3", "--variant", "hardened", "-q", "--json"});
  const auto plain = run_morphcheck({"check", "B0", "--engine", "z3", "--variant", "hardened", "-q", "--json", "--seed-states", "0"});
  ASSERT_EQ(seeded.exit_code, 0) << seeded.err;
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const json a = json::parse(seeded.out), b = json::parse(plain.out);
  EXPECT_EQ(a.at("verdicts"), b.at("verdicts"));
  EXPECT_GT(a.at("stats").at("invariant").at("seeds").get<int>(), 0);
  EXPECT_EQ(b.at("stats").at("invariant").at("seeds"), 0);
  EXPECT_GT(b.at("stats").at("invariant").at("rounds").get<int>(), a.at("stats").at("invariant").at("rounds").get<int>());
}

TEST(SymbolicCli, SeedStatesNeedTheAllKProof) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"check", "B0", "--seed-states", "10"},
                                               {"check", "B0", "--engine", "z3", "--depth", "4", "--seed-states", "10"}}) {
    const auto r = run_morphcheck(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(// The text names --engine combined since it takes seeds too.
                         "--seed-states sets the seeds of the proof for every K: it needs --engine z3 without --depth, "
                         "or --engine combined"),
              std::string::npos) << r.err;
  }
}

TEST(SymbolicCli, ExplicitKNeedsTheAllKProof) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"check", "B0", "--explicit-k", "2"},
                                               {"check", "B0", "--engine", "z3", "--depth", "4", "--explicit-k", "2"}}) {
    const auto r = run_morphcheck(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("--explicit-k sets how far --engine z3 searches explicitly what its proof for every K leaves "
                         "undecided: it needs --engine z3 without --depth"),
              std::string::npos) << r.err;
  }
  const auto r = run_morphcheck({"check", "B0", "--engine", "z3", "--explicit-k", "9"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--explicit-k"), std::string::npos) << r.err;
}

TEST(SymbolicCli, TheExplicitSearchIsReported) {
  // B0, paper, multiple entries, `jostle`: lock-on-sender and no-deadlock
  // are violated at K = 2 in 9 steps; BMC before Spacer finds both, so the
  // explicit search is not run (null in the JSON).
  const auto bmc = run_morphcheck(
      {"check", "B0", "--engine", "z3", "--variant", "paper", "--strategy", "multiple", "--faults", "jostle", "-q", "--json"});
  ASSERT_EQ(bmc.exit_code, 1) << bmc.err;
  EXPECT_TRUE(json::parse(bmc.out).at("stats").at("explicit").is_null());
  // B0L0, the same with `jostle`: the deadlock is 15 steps long (the explicit engine's
  // shortest at K = 2, 3 and 4; none at K = 1), beyond the 12 steps of BMC
  // before Spacer, and the explicit search after it finds it at K = 2.
  // The time limit is only a guard (3 s of CPU here): under a loaded
  // machine a 10 s limit left the explicit search no time.
  const std::vector<std::string> deadlock{"check", "B0L0", "--engine", "z3", "--variant", "paper", "--strategy", "multiple",
                                          "--faults", "jostle", "--property", "no-deadlock", "--time-limit", "300", "-q", "--json"};
  const auto found = run_morphcheck(deadlock);
  ASSERT_EQ(found.exit_code, 1) << found.err;
  const json f = json::parse(found.out);
  EXPECT_EQ(f.at("verdicts").at(0).at("verdict"), "violated");
  EXPECT_EQ(f.at("verdicts").at(0).at("trace_length"), 15);
  EXPECT_EQ(f.at("engine").at("trace_k"), 2);
  EXPECT_EQ(f.at("stats").at("explicit").at("found"), 1);
  EXPECT_EQ(f.at("stats").at("explicit").at("k_max"), 2);
  EXPECT_EQ(f.at("stats").at("explicit").at("k_done"), 1);
  EXPECT_EQ(f.at("stats").at("spacer").at("undecided"), 0);  // found before Spacer
  // --time-limit is one deadline for the whole run (docs/reliability.md):
  // at 2 s Spacer, undecided at K = 1, takes about all of it, so whether the
  // explicit search after it starts depends on the machine's load; either
  // way the property is incomplete, never holds; nor with --max-states
  // bounding that search.
  for (const std::vector<std::string>& more : {std::vector<std::string>{"--explicit-k", "1"},
                                               std::vector<std::string>{"--max-states", "100"}}) {
    std::vector<std::string> k1 = deadlock;
    k1[13] = "2";
    k1.insert(k1.end(), more.begin(), more.end());
    const auto open = run_morphcheck(k1);
    ASSERT_EQ(open.exit_code, 3) << open.err;
    const json o = json::parse(open.out);
    EXPECT_EQ(o.at("verdicts").at(0).at("verdict"), "incomplete");
    EXPECT_EQ(o.at("stats").at("explicit").is_null() ? 0 : o.at("stats").at("explicit").at("found").get<int>(), 0);
  }
}

// --engine combined (docs/z3-engine.md, "The combined engine"): the search at
// K beside Z3's proof for every K; each verdict says which decided it.
TEST(CombinedCli, SaysWhichEngineDecidedEachVerdict) {
  const auto r = run_morphcheck({"check", "B0", "-k", "2", "--faults", "jostle", "--engine", "combined", "-q", "--json", "-j", "1"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.at("engine").at("name"), "combined");
  EXPECT_EQ(j.at("engine").at("disagreements"), json::array());
  EXPECT_EQ(j.at("configuration").at("free_robots"), 2);
  for (const json& v : j.at("verdicts")) {
    const std::string p = v.at("property");
    if (p == "lock-on-sender" || p == "no-deadlock") {
      EXPECT_EQ(v.at("verdict"), "violated") << p;
      EXPECT_EQ(v.at("decided_by"), "explicit") << p;
      EXPECT_EQ(v.at("trace_length"), 9) << p;
    } else {
      // B0 at K = 2 is small: the search finishes, and Z3 proves these too.
      EXPECT_EQ(v.at("verdict"), "holds") << p;
      EXPECT_TRUE(v.at("decided_by") == "both" || v.at("decided_by") == "explicit") << p << " " << v.dump();
    }
  }
  EXPECT_TRUE(j.at("z3").contains("invariant"));
}

TEST(CombinedCli, AHoldsFromTheProofIsSaidSo) {
  // 50 states stop the search; Z3's proofs for every K decide.
  const auto r = run_morphcheck({"check", "B0", "-k", "3", "--variant", "hardened", "--engine", "combined",
                                 "--max-states", "50", "-q", "-j", "1"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(", K = 3, faults none\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  no-deadlock          holds\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("; holds by Z3's proof for every K (the search did not explore every state): no-double-docking, "
                       "no-overlap, lock-on-sender, shape-correct, beacon-discipline, no-deadlock\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\n  z3: "), std::string::npos) << r.out;
}

// A counterexample of the combined engine is the explicit search's, at its
// K: `trace` verifies it step by step against the model.
TEST(CombinedCli, ItsTraceIsVerifiedByTheTraceCommand) {
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("morphcheck_combined_" + std::to_string(::getpid()) + ".json")).string();
  const auto r =
      run_morphcheck({"check", "B0L0", "-k", "2", "--faults", "jostle", "--engine", "combined", "-q", "-j", "1", "--trace", file});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  // Small: the search explores every state before Z3 is done, and says so.
  EXPECT_NE(r.out.find("; Z3 was stopped once the search had explored every state\n"), std::string::npos) << r.out;
  const auto t = run_morphcheck({"trace", file});
  std::filesystem::remove(file);
  EXPECT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("verified: 9 steps of the model from its initial state, ending in a violation of lock-on-sender"),
            std::string::npos)
      << t.out;
}

TEST(CombinedCli, RefusesWhatItCannotDo) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"check", "B0", "-k", "any", "--engine", "combined"},
       "--engine combined searches one K explicitly beside Z3's proof for every K: give -k N, not 'any'"},
      {{"check", "B0", "--engine", "combined", "--depth", "4"},
       "--depth is --engine z3's bounded model checking: it needs --engine z3"},
      {{"check", "B0", "--engine", "combined", "--reduction", "por"},
       "--reduction por is the explicit engine's: it cannot be used with --engine combined"},
      {{"check", "B0", "--engine", "combined", "--explicit-k", "2"}, "--explicit-k sets how far --engine z3"},
      {{"check", "B0", "--engine", "combined", "--property", "eventually-assembled"},
       "--engine combined decides the safety properties only"},
      {{"check", "B0", "--engine", "combined", "--strategy", "single", "--variant", "paper", "--faults", "bus-loss"},
       "--engine combined: --engine z3 does not encode single entry, paper variant, with bus-loss"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_morphcheck(args);
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_EQ(r.out, "") << args.back();
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  }
}

// Organism 2, multiple entries, K = 4, IR loss and the knock-out (`jostle`):
// the search alone has not finished in an hour; combined, every safety
// verdict. About 30 s on two cores (docs/performance.md, "Current figures").
TEST(CombinedCli, Organism2WithFourCompetitorsAndIrLossIsDecided) {
  const auto r = run_morphcheck({"check", "organism2", "-k", "4", "--faults", "ir-loss,jostle", "--engine", "combined", "-q",
                                 "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const json j = json::parse(r.out);
  std::map<std::string, std::string> verdicts, by;
  std::map<std::string, json> lengths;
  for (const json& v : j.at("verdicts")) {
    verdicts[v.at("property")] = v.at("verdict");
    by[v.at("property")] = v.at("decided_by").is_null() ? "null" : v.at("decided_by").get<std::string>();
    lengths[v.at("property")] = v.at("trace_length");
  }
  for (const char* p : {"no-double-docking", "no-overlap", "shape-correct", "beacon-discipline"}) {
    EXPECT_EQ(verdicts[p], "holds") << p;
    EXPECT_EQ(by[p], "z3") << p;
  }
  EXPECT_EQ(verdicts["lock-on-sender"], "violated");
  EXPECT_EQ(lengths["lock-on-sender"], 9);
  EXPECT_EQ(verdicts["no-deadlock"], "violated");
  EXPECT_EQ(lengths["no-deadlock"], 25);  // at K = 2 with IR loss the deadlock is shorter; this is K = 4's shortest
  EXPECT_EQ(j.at("exhausted"), false);
  EXPECT_EQ(j.at("incomplete_reason"), nullptr);
  EXPECT_EQ(j.at("engine").at("proof_stopped_by_search"), false);  // Z3 finished: it decided the four
}

}  // namespace
}  // namespace morphcheck::testing
