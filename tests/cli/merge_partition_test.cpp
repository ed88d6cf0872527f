// `morphcheck merge` proves that its shards partition the sweep's matrix
// (issue 27, item 2): an emptied, copied, duplicated or edited shard is
// refused with exit 2 and a message naming the case.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "test_files.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;

/// The two shards of a small sweep (K = 1: counts do not depend on jostling), read once.
const std::vector<json>& shards() {
  static const std::vector<json> docs = [] {
    std::vector<json> out;
    for (const char* shard : {"1/2", "2/2"}) {
      const CommandResult r = run_morphcheck({"sweep", "-n", "3", "-k", "1", "--strategy", "both", "--json", "-q", "--shard", shard});
      out.push_back(json::parse(r.out));
    }
    return out;
  }();
  return docs;
}

CommandResult merge(const json& a, const json& b, const std::string& name) {
  const auto fa = scratch(name + "-a.json");
  const auto fb = scratch(name + "-b.json");
  write_text(fa, a.dump());
  write_text(fb, b.dump());
  return run_morphcheck({"merge", fa.string(), fb.string()});
}

/// The first case of shard `doc` whose status is `status`.
json& case_with(json& doc, const std::string& status) {
  for (json& c : doc.at("cases")) {
    if (c.at("status") == status) return c;
  }
  throw std::runtime_error("no case with status " + status);
}

TEST(MergePartition, TheTwoShardsMerge) {
  const CommandResult r = merge(shards()[0], shards()[1], "whole");
  EXPECT_NE(r.exit_code, 2) << r.err;
  EXPECT_EQ(json::parse(r.out).at("cases").size(), shards()[0].at("cases").size() + shards()[1].at("cases").size());
}

TEST(MergePartition, AnEmptiedShardIsRefused) {
  json b = shards()[1];
  b["cases"] = json::array();
  const CommandResult r = merge(shards()[0], b, "empty");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("merge: case 1 (single/paper/exclusive/k1/none) of shard 2/2 is missing"), std::string::npos) << r.err;
}

TEST(MergePartition, ACaseCopiedIntoAnotherShardIsRefused) {
  json b = shards()[1];
  b["cases"].push_back(shards()[0].at("cases").at(0));
  const CommandResult r = merge(shards()[0], b, "copied");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("merge: case 0 (seed, single/paper/exclusive/k1/none): given in shard 2/2, but it belongs to shard 1/2"),
            std::string::npos)
      << r.err;
}

TEST(MergePartition, ADuplicatedCaseIsRefused) {
  json a = shards()[0];
  a["cases"].push_back(a["cases"][0]);
  const CommandResult r = merge(a, shards()[1], "twice");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("merge: case 0 (seed, single/paper/exclusive/k1/none): given twice"), std::string::npos) << r.err;
}

TEST(MergePartition, ACaseOffTheMatrixIsRefused) {
  json a = shards()[0];
  a["cases"][0]["shape_index"] = 998;
  const CommandResult r = merge(a, shards()[1], "off");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("shape 998 is not in the matrix"), std::string::npos) << r.err;
}

TEST(MergePartition, AStatusThatContradictsItsVerdictsIsRefused) {
  json a = shards()[0];
  json& c = case_with(a, "holds");
  c["verdicts"][0]["verdict"] = "violated";
  const CommandResult r = merge(a, shards()[1], "status");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("status holds, but its verdicts make it violated"), std::string::npos) << r.err;
}

TEST(MergePartition, ANegativeOrHugeCountIsRefused) {
  json a = shards()[0];
  a["cases"][0]["states"] = -1;
  CommandResult r = merge(a, shards()[1], "states");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/cases/0: 'states': expected a whole number from 0 to 18446744073709551615, got -1"), std::string::npos)
      << r.err;
  a = shards()[0];
  a["version"] = 4294967298;  // 2 when read into 32 bits
  r = merge(a, shards()[1], "version");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'version': expected a whole number from 0 to 1000, got 4294967298"), std::string::npos) << r.err;
}

TEST(MergePartition, ShardsOfDifferentBuildsAreRefused) {
  json b = shards()[1];
  b["build"] = "morphcheck 0.0.1";
  const CommandResult r = merge(shards()[0], b, "build");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("merge: the reports come from different builds"), std::string::npos) << r.err;
}

TEST(MergePartition, AnInputThatIsNoRegularFileIsRefusedUnread) {
  const CommandResult r = run_morphcheck({"merge", "/dev/zero"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot read sweep report '/dev/zero': not a regular file"), std::string::npos) << r.err;
}

// Found by fuzz_sweep_shard (issue 27): a number no double holds escaped
// the reader as a JSON library exception ("failed: ...", exit 1). It is bad
// input, exit 2; and a message quoting the file's control bytes escapes them.
TEST(MergePartition, ANumberNoDoubleHoldsIsBadInput) {
  std::string text = shards()[1].dump();
  const std::size_t at = text.find("\"seconds\":");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 10, "5.7188e705,\"x\":");
  const auto fa = scratch("huge-a.json");
  const auto fb = scratch("huge-b.json");
  write_text(fa, shards()[0].dump());
  write_text(fb, text);
  CommandResult r = run_morphcheck({"merge", fa.string(), fb.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("huge-b.json: not JSON: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("number overflow parsing '5.7188e705'"), std::string::npos) << r.err;
  write_text(fb, "{\"format\": \"\x1b[2J\"");
  r = run_morphcheck({"merge", fa.string(), fb.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
}

}  // namespace
}  // namespace morphcheck::testing
