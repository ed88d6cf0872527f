// `morphcheck shapes`: the sweep's counts, JSON and listing.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;

TEST(ShapesCommand, JsonCountsPerSize) {
  const CommandResult r = run_morphcheck({"shapes", "--max-robots", "6", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j.size(), 6u);
  const int trees[] = {1, 3, 12, 55, 273, 1428};
  for (std::size_t i = 0; i < j.size(); ++i) {
    EXPECT_EQ(j[i]["robots"], i + 1);
    EXPECT_EQ(j[i]["trees"], trees[i]);
    for (const char* key : {"embeddable", "single_entry_open", "multiple_entries_open", "some_order_open"}) {
      EXPECT_TRUE(j[i].contains(key)) << key;
    }
  }
  EXPECT_EQ(j[3]["embeddable"], 53);  // LLL000 and RRR000 hit the socket
  EXPECT_EQ(j[5]["single_entry_open"], 1137);
  EXPECT_EQ(j[5]["multiple_entries_open"], 1130);
  EXPECT_EQ(j[5]["some_order_open"], 1144);
}

TEST(ShapesCommand, ListNamesEveryShape) {
  const CommandResult r = run_morphcheck({"shapes", "-n", "3", "--list"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("sequence\tembeddable\tsingle_entry_open\tmultiple_entries_open\tsome_order_open\n-\t1\t1\t1\t1\n"
                       "B0\t1\t1\t1\t1\n"),
            std::string::npos)
      << r.out;
  const CommandResult j = run_morphcheck({"shapes", "-n", "4", "--list", "--json"});
  const json all = json::parse(j.out);
  EXPECT_EQ(all[3]["shapes"].size(), 55u);
  EXPECT_EQ(all[2]["shapes"][0], json::parse(R"({"sequence":"BB00","embeddable":true,"single_entry_open":true,
      "multiple_entries_open":true,"some_order_open":true})"));
}

TEST(ShapesCommand, ProgressIsSilentForShortRunsAndOutOfRangeIsBadInput) {
  const CommandResult r = run_morphcheck({"shapes", "-n", "5", "--progress", "always"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.err.empty()) << r.err;  // under a second: no bar even when forced
  const CommandResult big = run_morphcheck({"shapes", "-n", "40"});
  EXPECT_EQ(big.exit_code, 2);
  EXPECT_EQ(big.err, "morphcheck: error: --max-robots must be between 1 and 11, got 40\n");
  EXPECT_EQ(run_morphcheck({"shapes"}).exit_code, 2);
  EXPECT_EQ(run_morphcheck({"shapes", "-n", "3", "--progress", "sometimes"}).exit_code, 2);
}

}  // namespace
}  // namespace morphcheck::testing
