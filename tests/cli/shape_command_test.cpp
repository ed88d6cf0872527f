// `morphcheck shape`, run as a user would: exit codes, text, JSON, SVG.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;

TEST(ShapeCommand, TextForOrganism2) {
  const CommandResult r = run_morphcheck({"shape", "organism2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("sequence: BBBLB00RB00000LB00RB00 (12 robots)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sortedNodeList: 2 5 6 7 10 11 9 8 3 4 1 0"), std::string::npos);
  EXPECT_NE(r.out.find("recruitmentNodeList: (2,0) (5,0) (6,0) (7,1) (10,0) (7,2) (9,0) (2,1) (3,0) (2,2) (1,0)"),
            std::string::npos);
  EXPECT_NE(r.out.find("branches: back BBBLB00RB00000 left LB00 right RB00"), std::string::npos);
  EXPECT_NE(r.out.find("single entry (sortedNodeList order) keeps each site open: yes"), std::string::npos);
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(ShapeCommand, JsonHasTheDocumentedKeys) {
  const CommandResult r = run_morphcheck({"shape", "organism2", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* key : {"sequence", "robots", "embeddable", "sorted_node_list", "recruitment_node_list", "branches",
                          "cells", "single_entry_open", "multiple_entries_open", "some_order_open"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["sequence"], "BBBLB00RB00000LB00RB00");
  EXPECT_EQ(j["robots"], 12);
  EXPECT_EQ(j["sorted_node_list"], json::parse("[2,5,6,7,10,11,9,8,3,4,1,0]"));
  EXPECT_EQ(j["recruitment_node_list"],
            json::parse("[[2,0],[5,0],[6,0],[7,1],[10,0],[7,2],[9,0],[2,1],[3,0],[2,2],[1,0]]"));
  EXPECT_EQ(j["branches"], json::parse(R"({"back":"BBBLB00RB00000","left":"LB00","right":"RB00"})"));
  EXPECT_EQ(j["cells"].size(), 12u);
  EXPECT_EQ(j["format"], "morphcheck-shape-report");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["cells"][0], json::parse(R"({"robot":2,"x":0,"y":0,"heading":"north"})"));
  EXPECT_EQ(j["embeddable"], true);
  EXPECT_EQ(j["single_entry_open"], true);
}

TEST(ShapeCommand, JsonForAClosedSiteAndAbsentBranches) {
  const CommandResult r = run_morphcheck({"shape", "--json", "RBRR0000"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["branches"]["back"], nullptr);
  EXPECT_EQ(j["branches"]["right"], "RBRR0000");
  EXPECT_EQ(j["single_entry_open"], false);
  EXPECT_EQ(j["some_order_open"], false);
  EXPECT_EQ(j["single_entry_closure"]["cause"], "approach-is-socket");
  EXPECT_EQ(j["single_entry_closure"]["robot"], 4);
}

TEST(ShapeCommand, SvgIsWrittenWhole) {
  const auto dir = std::filesystem::temp_directory_path() / "morphcheck_svg_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "cross.svg";
  const CommandResult r = run_morphcheck({"shape", "cross", "--svg", path.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(path);
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(svg.starts_with("<svg")) << svg;
  EXPECT_TRUE(svg.ends_with("</svg>\n"));
  // Only the picture: no temporary file left beside it.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
  const CommandResult bad = run_morphcheck({"shape", "cross", "--svg", (dir / "no/such/dir.svg").string()});
  EXPECT_EQ(bad.exit_code, 2);  // as check --trace: printed first, then exit 2 naming the file
  EXPECT_NE(bad.err.find("cannot write"), std::string::npos) << bad.err;
  std::filesystem::remove_all(dir);
}

TEST(ShapeCommand, BadSequenceExitsTwoWithThePosition) {
  const CommandResult r = run_morphcheck({"shape", "BBX0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err, "morphcheck: error: bad sequence: unknown symbol 'X' at column 3: expected B, L, R or 0\n");
  EXPECT_EQ(run_morphcheck({"shape", "BBBLB00RB000000"}).err,
            "morphcheck: error: bad sequence: unbalanced '0' at column 15: no open branch to close\n");
}

TEST(ShapeCommand, BadShapeFileExitsTwoWithFileLineColumn) {
  const auto dir = std::filesystem::temp_directory_path() / "morphcheck_bad_shape_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "organism2.shape";
  std::ofstream(path) << "morphcheck-shape 1\nname: organism2\nsequence: BBBLB00RB0X000LB00RB00\n";
  const CommandResult r = run_morphcheck({"shape", path.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, path.string() +
                       ":3:21: error: in the sequence: unknown symbol 'X' at column 11: expected B, L, R or 0\n");
  std::filesystem::remove_all(dir);
}

TEST(ShapeCommand, UnknownNameAndBadUsageExitTwo) {
  const CommandResult unknown = run_morphcheck({"shape", "organism3"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown shape 'organism3'"), std::string::npos) << unknown.err;
  EXPECT_EQ(run_morphcheck({"shape"}).exit_code, 2);
  EXPECT_EQ(run_morphcheck({"shape", "B0", "--bogus"}).exit_code, 2);
  EXPECT_EQ(run_morphcheck({}).exit_code, 2);
}

TEST(ShapeCommand, HelpEverywhereExitsZero) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--help"}, {"shape", "--help"},
                                               {"shapes", "--help"}}) {
    const CommandResult r = run_morphcheck(args);
    EXPECT_EQ(r.exit_code, 0) << args.back();
    EXPECT_NE(r.out.find("Usage:"), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace morphcheck::testing
