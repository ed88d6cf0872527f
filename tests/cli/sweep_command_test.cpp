// `morphcheck sweep` and `morphcheck merge` through the built binary: the
// counts against the geometric pre-analysis, shards that merge into the
// unsharded report, valid JUnit XML, exit codes, and traces.

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "morphcheck/organisms/enumerate.hpp"
#include "morphcheck/organisms/shape_analysis.hpp"
#include "run_command.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("morphcheck_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The cases without their timing, which is all that may differ between runs.
json untimed_cases(const json& report) {
  json cases = report.at("cases");
  for (auto& c : cases) c.erase("seconds");
  return cases;
}

json untimed_summary(const json& report) {
  json rows = report.at("summary");
  for (auto& r : rows) r.erase("seconds");
  return rows;
}

/// Well-formed XML, checked by an XML parser that knows nothing of us.
bool well_formed_xml(const fs::path& file) {
  const std::string cmd = "python3 -c 'import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])' " + file.string();
  return std::system(cmd.c_str()) == 0;
}

TEST(Sweep, CondemnedCountsAgreeWithThePreAnalysis) {
  const CommandResult r = run_morphcheck({"sweep", "--max-robots", "5", "--strategy", "single,multiple", "--json", "-q",
                                          "--jobs", "2", "--max-states", "1"});
  ASSERT_NE(r.exit_code, 2) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_EQ(doc.at("format"), "morphcheck-sweep");
  EXPECT_EQ(doc.at("version"), 3);
  for (std::size_t n = 1; n <= 5; ++n) {
    std::size_t single = 0, multiple = 0, trees = 0;
    organisms::AnalysisOptions quick;
    quick.explain = false;
    organisms::for_each_tree(n, [&](const organisms::Tree& t, std::string_view) {
      const auto a = organisms::analyse_shape(t, quick);
      single += !(a.embeddable && a.single_entry_open);
      multiple += !(a.embeddable && a.multiple_entries_open);
      ++trees;
      return true;
    });
    std::size_t got_single = 0, got_multiple = 0, cases = 0;
    for (const json& c : doc.at("cases")) {
      if (c.at("robots") != n) continue;
      ++cases;
      const bool condemned = c.at("status") == "condemned";
      if (condemned) {
        EXPECT_FALSE(c.at("reason").is_null());
      }
      const bool is_single = c.at("configuration").at("strategy") == "single";
      (is_single ? got_single : got_multiple) += condemned;
    }
    EXPECT_EQ(cases, 2 * trees) << "n = " << n;
    EXPECT_EQ(got_single, single) << "n = " << n;
    EXPECT_EQ(got_multiple, multiple) << "n = " << n;
  }
  // A state limit of 1 stops every search beyond the seed alone (one state):
  // incomplete, exit 3, never holds.
  EXPECT_EQ(r.exit_code, 3);
  for (const json& c : doc.at("cases")) {
    if (c.at("robots") > 1) {
      EXPECT_NE(c.at("status"), "holds");
    }
  }
}

TEST(Sweep, MergedShardsEqualTheUnshardedRun) {
  const fs::path dir = temp_dir("sweep_shards");
  const std::vector<std::string> base{"sweep", "--max-robots", "4", "--strategy", "single,multiple", "-k", "1,2",
                                      "--property", "all,always-assemblable", "--json", "-q", "--jobs", "2"};
  const CommandResult whole = run_morphcheck(base);
  ASSERT_TRUE(whole.exit_code == 0 || whole.exit_code == 1) << whole.err;
  std::vector<std::string> merge{"merge"};
  for (int i = 1; i <= 3; ++i) {
    auto args = base;
    args.insert(args.end(), {"--shard", std::to_string(i) + "/3"});
    const CommandResult part = run_morphcheck(args);
    ASSERT_NE(part.exit_code, 2) << part.err;
    const fs::path file = dir / ("shard" + std::to_string(i) + ".json");
    std::ofstream(file) << part.out;
    merge.push_back(file.string());
  }
  const fs::path junit = dir / "merged.xml";
  merge.insert(merge.end(), {"--junit", junit.string()});
  const CommandResult merged = run_morphcheck(merge);
  ASSERT_EQ(merged.exit_code, whole.exit_code) << merged.err;
  const json a = json::parse(whole.out);
  const json b = json::parse(merged.out);
  EXPECT_EQ(untimed_cases(a), untimed_cases(b));
  EXPECT_EQ(untimed_summary(a), untimed_summary(b));
  EXPECT_EQ(a.at("matrix"), b.at("matrix"));
  EXPECT_EQ(b.at("shard").at("count"), 1);
  EXPECT_TRUE(well_formed_xml(junit));
  // A shard missing is refused, not silently merged.
  const CommandResult partial = run_morphcheck({"merge", merge[1], merge[2]});
  EXPECT_EQ(partial.exit_code, 2);
  EXPECT_NE(partial.err.find("missing"), std::string::npos) << partial.err;
}

TEST(Sweep, AViolationFailsWithItsPropertyReasonAndTrace) {
  const fs::path dir = temp_dir("sweep_traces");
  const fs::path junit = dir / "sweep.xml";
  const fs::path md = dir / "summary.md";
  const CommandResult r = run_morphcheck({"sweep", "--shapes", (dir / "shapes.txt").string(), "-q"});
  EXPECT_EQ(r.exit_code, 2) << "a missing shapes file is bad input";
  std::ofstream(dir / "shapes.txt") << "# two shapes\nB0\norganism1\n";
  const CommandResult v = run_morphcheck({"sweep", "--shapes", (dir / "shapes.txt").string(), "--strategy", "multiple",
                                          "--faults", "ir-loss:docking-ready", "--docking-give-up", "off", "--property", "always-assemblable", "-q",
                                          "--junit", junit.string(), "--markdown", md.string(), "--traces",
                                          (dir / "traces").string()});
  EXPECT_EQ(v.exit_code, 1) << v.out << v.err;
  ASSERT_TRUE(well_formed_xml(junit));
  const std::string xml = read(junit);
  EXPECT_NE(xml.find("<failure type=\"violated\" message=\"always-assemblable: "), std::string::npos) << xml;
  EXPECT_NE(xml.find("trace: " + (dir / "traces").string()), std::string::npos) << xml;
  EXPECT_NE(xml.find("<testcase classname=\"morphcheck.sweep.n2.multiple/paper/exclusive/k1/ir-loss:docking-ready\" "
                     "name=\"B0\""), std::string::npos) << xml;
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir / "traces")) {
    ++files;
    const json t = json::parse(read(e.path()));
    EXPECT_EQ(t.at("format"), "morphcheck-trace");
    EXPECT_EQ(t.at("configuration").at("property"), "always-assemblable");
  }
  EXPECT_EQ(files, 2u);
  EXPECT_NE(read(md).find("FAILED"), std::string::npos);
  EXPECT_NE(v.out.find("failures:"), std::string::npos);
}

// Multiple entries: the mirror image of a shape already in the list takes
// its outcome (cli/sweep_mirror.hpp); searching it as well gives the same.
TEST(Sweep, AMirrorTwinHasTheOutcomeItsSearchWouldGive) {
  const std::vector<std::string> base{"sweep", "--max-robots", "4", "--strategy", "single,multiple", "-k", "2",
                                      "--faults", "ir-loss", "--docking-give-up", "off", "--property", "all,always-assemblable", "--json", "-q",
                                      "--jobs", "2"};
  const CommandResult shared = run_morphcheck(base);
  auto args = base;
  args.push_back("--no-mirror");
  const CommandResult searched = run_morphcheck(args);
  ASSERT_EQ(shared.exit_code, 1) << shared.err;
  ASSERT_EQ(searched.exit_code, 1) << searched.err;
  const json a = json::parse(shared.out);
  const json b = json::parse(searched.out);
  EXPECT_EQ(a.at("version"), 3);
  ASSERT_EQ(a.at("cases").size(), b.at("cases").size());
  int twins = 0;
  for (std::size_t i = 0; i < a.at("cases").size(); ++i) {
    const json& x = a.at("cases")[i];
    const json& y = b.at("cases")[i];
    SCOPED_TRACE(x.at("sequence").get<std::string>() + " " + x.at("configuration").at("strategy").get<std::string>());
    for (const char* key : {"status", "verdicts", "property", "states"}) EXPECT_EQ(x.at(key), y.at(key)) << key;
    EXPECT_TRUE(y.at("mirror_of").is_null());
    if (x.at("mirror_of").is_null()) continue;
    ++twins;
    EXPECT_EQ(x.at("configuration").at("strategy"), "multiple");
    if (!x.at("reason").is_null()) {
      EXPECT_EQ(x.at("reason").get<std::string>().rfind("as its mirror image " + x.at("mirror_of").get<std::string>(), 0),
                0u);
    }
  }
  EXPECT_EQ(twins, 1 + 5 + 25);  // R0; and of the 12 and 55 shapes of 3 and 4 robots, all but 2 and 5 own images, in pairs
  // Asked for traces, every case is searched: each counterexample is its own.
  auto traced = base;
  traced.insert(traced.end(), {"--traces", temp_dir("sweep_mirror_traces").string()});
  const json t = json::parse(run_morphcheck(traced).out);
  for (const json& c : t.at("cases")) EXPECT_TRUE(c.at("mirror_of").is_null());
  // The text report says how many cases were not searched.
  auto text = base;
  text.erase(std::find(text.begin(), text.end(), "--json"));
  EXPECT_NE(run_morphcheck(text).out.find("31 cases not searched: each has the outcome of its mirror image"),
            std::string::npos);
}

// Without --traces a case whose every property is violated stops at the
// end of that breadth-first level (docs/checker.md, "Sweeps"): the same
// verdict table as --explore-all, fewer states only where it stopped, and
// mirror twins still count alike (the count is a whole number of levels).
TEST(Sweep, StoppingWhenDecidedKeepsEveryVerdict) {
  const std::vector<std::string> base{"sweep", "--max-robots", "4", "--strategy", "single,multiple", "-k", "2",
                                      "--faults", "ir-loss", "--docking-give-up", "off", "--property", "no-deadlock,always-assemblable", "--json",
                                      "-q", "--jobs", "2"};
  const CommandResult early = run_morphcheck(base);
  auto all_args = base;
  all_args.push_back("--explore-all");
  const CommandResult all = run_morphcheck(all_args);
  auto twins_args = base;
  twins_args.push_back("--no-mirror");
  const CommandResult searched = run_morphcheck(twins_args);
  ASSERT_EQ(early.exit_code, 1) << early.err;
  ASSERT_EQ(all.exit_code, 1) << all.err;
  const json a = json::parse(early.out);
  const json b = json::parse(all.out);
  const json t = json::parse(searched.out);
  ASSERT_EQ(a.at("cases").size(), b.at("cases").size());
  ASSERT_EQ(a.at("cases").size(), t.at("cases").size());
  int stopped = 0;
  for (std::size_t i = 0; i < a.at("cases").size(); ++i) {
    const json& x = a.at("cases")[i];
    const json& y = b.at("cases")[i];
    SCOPED_TRACE(x.at("sequence").get<std::string>() + " " + x.at("configuration").at("strategy").get<std::string>());
    for (const char* key : {"status", "verdicts", "property", "reason", "mirror_of"}) EXPECT_EQ(x.at(key), y.at(key)) << key;
    EXPECT_EQ(y.at("stopped_when_decided"), false);
    for (const char* key : {"status", "verdicts", "property", "states", "stopped_when_decided"}) {
      EXPECT_EQ(x.at(key), t.at("cases")[i].at(key)) << key << ": a twin counts as its own search";
    }
    if (x.at("stopped_when_decided").get<bool>()) {
      ++stopped;
      EXPECT_EQ(x.at("status"), "violated");
      EXPECT_LT(x.at("states").get<std::uint64_t>(), y.at("states").get<std::uint64_t>());
    } else {
      EXPECT_EQ(x.at("states"), y.at("states"));
    }
  }
  EXPECT_GT(stopped, 10);
  EXPECT_EQ(untimed_summary(a).size(), untimed_summary(b).size());
  for (std::size_t n = 0; n < untimed_summary(a).size(); ++n) {
    json ra = untimed_summary(a)[n], rb = untimed_summary(b)[n];
    ra.erase("states");
    rb.erase("states");
    EXPECT_EQ(ra, rb) << "the verdict table";
  }
  // The text report says how many stopped; --traces explores everything.
  auto text = base;
  text.erase(std::find(text.begin(), text.end(), "--json"));
  EXPECT_NE(run_morphcheck(text).out.find(std::to_string(stopped) + " cases stopped once every property was violated"),
            std::string::npos);
  auto traced = base;
  traced.insert(traced.end(), {"--traces", temp_dir("sweep_early_traces").string()});
  for (const json& c : json::parse(run_morphcheck(traced).out).at("cases")) EXPECT_EQ(c.at("stopped_when_decided"), false);
}

// A self-mirror shape under multiple entries is searched up to its mirror
// image (docs/checker.md, "Sweeps"): on a pinned slice (self-mirror shapes,
// one whose map is the identity, one that is not its own image; both
// strategies) the reduced sweep has the full one's verdict table, counts
// one state per orbit exactly where the map applies (at least half the
// states, fewer than all), says so, and writes traces that verify.
TEST(Sweep, TheMirrorQuotientKeepsEveryVerdict) {
  const fs::path dir = temp_dir("sweep_quotient");
  const fs::path list = dir / "shapes.txt";
  std::ofstream(list) << "L0R0\nBL0R00\nB0L0R0\nLB00RB00\nBB00  # identity\nLB00R0  # not its own image\n";
  const std::vector<std::string> base{"sweep", "--shapes", list.string(), "--strategy", "single,multiple", "-k", "2",
                                      "--faults", "ir-loss", "--docking-give-up", "off", "--property", "all,always-assemblable", "--json", "-q",
                                      "--jobs", "2"};
  const CommandResult reduced = run_morphcheck(base);
  auto full_args = base;
  full_args.push_back("--no-symmetry");
  const CommandResult full = run_morphcheck(full_args);
  ASSERT_EQ(reduced.exit_code, 1) << reduced.err;
  ASSERT_EQ(full.exit_code, 1) << full.err;
  const json a = json::parse(reduced.out);
  const json b = json::parse(full.out);
  ASSERT_EQ(a.at("cases").size(), 12u);
  ASSERT_EQ(b.at("cases").size(), 12u);
  const std::vector<std::string> self_mirror{"L0R0", "BL0R00", "B0L0R0", "LB00RB00"};
  int up_to_mirror = 0;
  for (std::size_t i = 0; i < a.at("cases").size(); ++i) {
    const json& x = a.at("cases")[i];
    const json& y = b.at("cases")[i];
    const std::string seq = x.at("sequence");
    const bool multiple = x.at("configuration").at("strategy") == "multiple";
    SCOPED_TRACE(seq + (multiple ? " multiple" : " single"));
    for (const char* key : {"status", "verdicts", "property"}) EXPECT_EQ(x.at(key), y.at(key)) << key;
    EXPECT_EQ(y.at("states_up_to_mirror"), false);
    const bool expected = multiple && std::find(self_mirror.begin(), self_mirror.end(), seq) != self_mirror.end();
    EXPECT_EQ(x.at("states_up_to_mirror").get<bool>(), expected);
    const auto rs = x.at("states").get<std::uint64_t>();
    const auto fs_ = y.at("states").get<std::uint64_t>();
    if (expected) {
      ++up_to_mirror;
      EXPECT_LT(rs, fs_);
      EXPECT_GE(2 * rs, fs_) << "an orbit has at most two states";
    } else {
      EXPECT_EQ(rs, fs_);
    }
  }
  EXPECT_EQ(up_to_mirror, 4);
  EXPECT_EQ(a.at("cases")[1].at("sequence"), "L0R0");
  EXPECT_EQ(b.at("cases")[1].at("states"), 679u);
  EXPECT_EQ(a.at("cases")[1].at("states"), 348u);  // (679 + 17 fixed) / 2
  // The text report says how the states were counted.
  auto text = base;
  text.erase(std::find(text.begin(), text.end(), "--json"));
  EXPECT_NE(run_morphcheck(text).out.find("4 cases of self-mirror shapes searched up to the mirror image: states "
                                          "counted one per mirror orbit"),
            std::string::npos);
  // Every counterexample lifted from the quotient is a run of the model.
  auto traced = base;
  const fs::path traces = dir / "traces";
  traced.insert(traced.end(), {"--traces", traces.string()});
  const json t = json::parse(run_morphcheck(traced).out);
  int verified = 0;
  for (const json& c : t.at("cases")) {
    if (!c.at("states_up_to_mirror").get<bool>()) continue;
    ASSERT_FALSE(c.at("trace_file").is_null());
    const CommandResult v = run_morphcheck({"trace", c.at("trace_file").get<std::string>()});
    EXPECT_EQ(v.exit_code, 0) << v.err;
    EXPECT_NE(v.out.find("verified"), std::string::npos);
    ++verified;
  }
  EXPECT_EQ(verified, 4);
}

TEST(Sweep, BadOptionsAreBadInput) {
  EXPECT_EQ(run_morphcheck({"sweep", "--max-robots", "2", "--shard", "4/3"}).exit_code, 2);
  EXPECT_EQ(run_morphcheck({"sweep", "--max-robots", "2", "--variant", "nonsense"}).exit_code, 2);
  EXPECT_EQ(run_morphcheck({"sweep", "--max-robots", "2", "--fairness", "sometimes"}).exit_code, 2);
  EXPECT_EQ(run_morphcheck({"sweep"}).exit_code, 2);
}

}  // namespace
}  // namespace morphcheck::testing
