// Every tree of n robots, exactly once, in canonical order.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "morphcheck/organisms/enumerate.hpp"
#include "morphcheck/organisms/sequence.hpp"

namespace morphcheck::organisms {
namespace {

// The canonical order: lexicographic with B < L < R < 0.
bool canonical_less(const std::string& a, const std::string& b) {
  auto rank = [](char c) { return std::string_view("BLR0").find(c); };
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(),
                                      [&](char x, char y) { return rank(x) < rank(y); });
}

TEST(Enumerate, CountsMatchTheTernaryTreeNumbers) {
  const std::uint64_t expected[] = {1, 3, 12, 55, 273, 1428, 7752, 43263};
  for (std::size_t n = 1; n <= 8; ++n) {
    EXPECT_EQ(for_each_sequence(n, [](std::string_view) { return true; }), expected[n - 1]) << n << " robots";
    EXPECT_EQ(tree_count(n), expected[n - 1]);
  }
  EXPECT_EQ(tree_count(9), 246675u);
  EXPECT_EQ(tree_count(0), 0u);
}

TEST(Enumerate, SmallSizesInCanonicalOrder) {
  EXPECT_EQ(all_sequences(1), (std::vector<std::string>{""}));
  EXPECT_EQ(all_sequences(2), (std::vector<std::string>{"B0", "L0", "R0"}));
  EXPECT_EQ(all_sequences(3), (std::vector<std::string>{"BB00", "BL00", "BR00", "B0L0", "B0R0", "LB00", "LL00",
                                                        "LR00", "L0R0", "RB00", "RL00", "RR00"}));
}

TEST(Enumerate, NoShapeTwiceAndSortedUpToEightRobots) {
  for (std::size_t n = 1; n <= 8; ++n) {
    const std::vector<std::string> all = all_sequences(n);
    EXPECT_TRUE(std::is_sorted(all.begin(), all.end(), canonical_less)) << n;
    const std::set<std::string> distinct(all.begin(), all.end());
    EXPECT_EQ(distinct.size(), all.size()) << n;
  }
}

TEST(Enumerate, RoundTripSequenceTreeSequenceUpToSevenRobots) {
  for (std::size_t n = 1; n <= 7; ++n) {
    std::set<std::string> seen;
    for_each_tree(n, [&](const Tree& tree, std::string_view text) {
      EXPECT_EQ(tree.size(), n);
      EXPECT_EQ(tree.sequence(), text);
      EXPECT_EQ(text.size(), 2 * (n - 1));
      EXPECT_TRUE(parse_sequence(tree.sequence()) == tree);
      seen.insert(tree.sequence());
      return true;
    });
    EXPECT_EQ(seen.size(), tree_count(n));
  }
}

TEST(Enumerate, VisitorCanStopEarly) {
  int calls = 0;
  const auto visited = for_each_sequence(5, [&](std::string_view) { return ++calls < 10; });
  EXPECT_EQ(calls, 10);
  EXPECT_EQ(visited, 10u);
}

TEST(Enumerate, RejectsZeroRobots) {
  EXPECT_THROW(for_each_sequence(0, [](std::string_view) { return true; }), std::invalid_argument);
}

}  // namespace
}  // namespace morphcheck::organisms
