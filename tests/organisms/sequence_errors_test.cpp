// Bad sequences get a message with the position and what was expected.

#include <gtest/gtest.h>

#include <string>

#include "morphcheck/organisms/sequence.hpp"

namespace morphcheck::organisms {
namespace {

// The message and column of the ParseError that parsing `text` raises.
std::pair<std::string, std::size_t> error_of(const std::string& text, std::size_t max_robots = kMaxRobots) {
  try {
    parse_sequence(text, max_robots);
  } catch (const ParseError& e) {
    return {e.what(), e.column()};
  }
  return {"(parsed)", 0};
}

TEST(SequenceErrors, UnknownSymbol) {
  EXPECT_EQ(error_of("BBX0"), std::make_pair(std::string("unknown symbol 'X' at column 3: expected B, L, R or 0"),
                                             std::size_t{3}));
  EXPECT_EQ(error_of("b0").first, "unknown symbol 'b' at column 1: expected B, L, R or 0");
  EXPECT_EQ(error_of("B 0").first, "unknown symbol byte 0x20 at column 2: expected B, L, R or 0");
}

TEST(SequenceErrors, UnbalancedZero) {
  EXPECT_EQ(error_of("0"), std::make_pair(std::string("unbalanced '0' at column 1: no open branch to close"),
                                          std::size_t{1}));
  EXPECT_EQ(error_of("B00").second, 3u);
}

TEST(SequenceErrors, TrailingOpenBranch) {
  EXPECT_EQ(error_of("BB0"), std::make_pair(std::string("unbalanced sequence: 1 branch still open at the end "
                                                        "(column 4); expected '0'"),
                                            std::size_t{4}));
  EXPECT_EQ(error_of("BBL").first, "unbalanced sequence: 3 branches still open at the end (column 4); expected '0'");
}

TEST(SequenceErrors, NonCanonicalBranchOrderAndRepeatedSide) {
  EXPECT_EQ(error_of("L0B0").first, "'B' at column 3: branches must come in the order B, L, R");
  EXPECT_EQ(error_of("B0B0").first, "'B' at column 3: robot 0 already has a back child");
}

TEST(SequenceErrors, OverTheSizeLimit) {
  EXPECT_EQ(error_of("BBB000", 3), std::make_pair(std::string("sequence too long at column 3: more than 3 robots"),
                                                  std::size_t{3}));
  std::string chain(kMaxRobots, 'B');
  chain += std::string(kMaxRobots, '0');
  EXPECT_EQ(error_of(chain).first, "sequence too long at column 32: more than 32 robots");
  EXPECT_NO_THROW(parse_sequence(chain.substr(1, 2 * kMaxRobots - 2)));
}

TEST(SequenceErrors, EmptySequenceIsTheSeedAlone) {
  const Tree tree = parse_sequence("");
  EXPECT_EQ(tree.size(), 1u);
  EXPECT_EQ(tree.sequence(), "");
}

}  // namespace
}  // namespace morphcheck::organisms
