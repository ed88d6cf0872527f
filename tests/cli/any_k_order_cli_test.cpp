// `check --free-robots any`, `shape --synthesize-order` and `check --order`
// from the command line: the cap in the report, re-checked violations,
// refused option values and order files, a synthesized order verified.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "test_files.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;

TEST(AnyKCli, ReportSaysTheCapAndTheVerdictForEveryK) {
  const auto r = run_morphcheck({"check", "B0", "--free-robots", "any", "--variant", "hardened", "-q"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("K = any (cap 2)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no-deadlock          holds  (every K)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("capped model (cap 2, K >= 2): 2597 states"), std::string::npos) << r.out;
}

TEST(AnyKCli, WithoutTheKnockOutThePaperVariantHoldsForEveryK) {
  const auto r = run_morphcheck({"check", "B0", "--free-robots", "any", "-q"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("lock-on-sender       holds  (every K)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no-deadlock          holds  (every K)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("capped model (cap 2, K >= 2): 775 states"), std::string::npos) << r.out;
}

TEST(AnyKCli, ViolationIsReCheckedAtAConcreteK) {
  const auto trace = scratch("anyk_cx.json");
  const auto r = run_morphcheck(
      {"check", "B0", "--free-robots", "any", "--cap", "3", "--faults", "jostle", "-q", "--trace", trace.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("K = any (cap 3)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lock-on-sender       violated  (at K = 2, counterexample of 9 steps)"), std::string::npos) << r.out;
  // The counterexample is a concrete run: `trace` checks it against K = 2.
  const auto t = run_morphcheck({"trace", trace.string()});
  EXPECT_EQ(t.exit_code, 0) << t.err;
  EXPECT_EQ(json::parse(read_text(trace))["configuration"]["free_robots"], 2);
}

TEST(AnyKCli, JsonNamesTheCap) {
  const auto r = run_morphcheck({"check", "B0", "--free-robots", "any", "--faults", "jostle", "--json", "-q"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_EQ(doc["format"], "morphcheck-check-any-k");
  EXPECT_EQ(doc["version"], 1);
  EXPECT_EQ(doc["configuration"]["free_robots"], "any");
  EXPECT_EQ(doc["configuration"]["cap"], 2);
  EXPECT_EQ(doc["configuration"]["max_k"], 3);
  bool lock = false;
  for (const auto& v : doc["verdicts"]) {
    if (v["property"] != "lock-on-sender") continue;
    lock = true;
    EXPECT_EQ(v["verdict"], "violated");
    EXPECT_EQ(v["capped_verdict"], "violated");
    EXPECT_EQ(v["k"], 2);
    EXPECT_EQ(v["k_tried"], json::array({1, 2}));
  }
  EXPECT_TRUE(lock);
}

void expect_bad(const std::vector<std::string>& args, const std::string& message) {
  const auto r = run_morphcheck(args);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(AnyKCli, BadValuesExitTwo) {
  expect_bad({"check", "B0", "--free-robots", "many"},
             "--free-robots: 'many' is neither 'any' nor a number of free robots from 1 to 8");
  expect_bad({"check", "B0", "--free-robots", "any", "--cap", "1"}, "--cap: Value 1 not in range 2 to 8");
  expect_bad({"check", "B0", "--free-robots", "any", "--cap", "x"}, "--cap");
  expect_bad({"check", "B0", "--cap", "3"}, "--cap and --max-k need --free-robots any");
  expect_bad({"check", "B0", "--free-robots", "any", "--cap", "3", "--max-k", "2"},
             "--max-k 2 is below the cap 3: no concrete K would check a violation");
  expect_bad({"check", "B0", "--free-robots", "any", "--property", "always-assemblable"},
             "--free-robots any decides the safety properties only");
}

// BBL000LR00: in pre-order robot 3 stands on robot 5's approach cell; Z3
// finds an order that docks robot 5 first.
TEST(OrderCli, SynthesizedOrderIsWrittenAndVerified) {
  const auto file = scratch("bbl.order");
  auto r = run_morphcheck({"shape", "BBL000LR00", "--synthesize-order", "--order-file", file.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("assembly order (Z3): 0"), std::string::npos) << r.out;
  const std::string text = read_text(file);
  EXPECT_EQ(text.rfind("# ", 0), 0u) << text;
  EXPECT_NE(text.find("morphcheck-order 1\nshape BBL000LR00\norder 0 "), std::string::npos) << text;
  r = run_morphcheck({"check", "BBL000LR00", "--strategy", "single", "--order", file.string(), "-q"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("beacon-discipline    holds"), std::string::npos) << r.out;
  // The paper's pre-order on the same shape leaves a site closed for ever.
  r = run_morphcheck({"check", "BBL000LR00", "--strategy", "single", "-q"});
  EXPECT_NE(r.exit_code, 0) << r.out;
}

TEST(OrderCli, NoOrderExistsIsSaidAndNothingWritten) {
  // RBRR0000: the socket is robot 4's approach cell in every order.
  const auto file = scratch("none.order");
  const auto r = run_morphcheck({"shape", "RBRR0000", "--synthesize-order", "--order-file", file.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("assembly order (Z3): none exists"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("no assembly order exists for this shape: nothing written to"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(OrderCli, BadOrderFilesAreRefusedWithFileLineColumn) {
  const auto file = scratch("bad.order");
  write_text(file, "morphcheck-order 1\nshape BB0L00\norder 0 2 1 3\n");
  expect_bad({"check", "BB0L00", "--strategy", "single", "--order", file.string()},
             file.string() + ":3:9: error: robot 2 comes before its parent 1");
  write_text(file, "morphcheck-order 1\nshape BB0L00\norder 0 1 x 3\n");
  expect_bad({"check", "BB0L00", "--strategy", "single", "--order", file.string()},
             file.string() + ":3:11: error: unknown robot 'x'");
  write_text(file, "morphcheck-order 1\nshape B0\norder 0 1\n");
  expect_bad({"check", "BB0L00", "--strategy", "single", "--order", file.string()},
             file.string() + ":2:7: error: the order is for shape 'B0', not for the shape checked ('BB0L00')");
  write_text(file, "morphcheck-order 1\nshape BB0L00\norder 0 1 3 2\n");
  expect_bad({"check", "BB0L00", "--order", file.string()}, "--order sets the single-entry strategy's assembly order");
}

}  // namespace
}  // namespace morphcheck::testing
