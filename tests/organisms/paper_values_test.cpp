// The worked values of docs/shapes.md (the paper's organisms 1 and 2), exactly.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "morphcheck/organisms/node_lists.hpp"
#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/organisms/shape_library.hpp"

namespace morphcheck::organisms {
namespace {

std::vector<std::string> sorted_names(const Tree& tree) {
  std::vector<std::string> out;
  for (NodeId id : sorted_node_list(tree)) out.push_back(tree.display_name(id));
  return out;
}

std::vector<std::pair<std::string, int>> recruitment_names(const Tree& tree) {
  std::vector<std::pair<std::string, int>> out;
  for (const Recruitment& r : recruitment_node_list(tree)) {
    out.emplace_back(tree.display_name(r.recruiter), static_cast<int>(r.side));
  }
  return out;
}

using Pairs = std::vector<std::pair<std::string, int>>;

TEST(PaperValues, Organism1SequenceAndNodeLists) {
  const Shape shape = *library_shape("organism1");
  EXPECT_EQ(shape.tree.sequence(), "BBBB00RBBLB00RB0000000");
  EXPECT_EQ(shape.tree.size(), 12u);
  EXPECT_EQ(sorted_names(shape.tree),
            (std::vector<std::string>{"0", "1", "2", "3", "4", "5", "6", "7", "10", "11", "9", "8"}));
  EXPECT_EQ(recruitment_names(shape.tree), (Pairs{{"0", 0}, {"1", 0}, {"2", 0}, {"3", 0}, {"2", 2}, {"5", 0},
                                                  {"6", 0}, {"7", 1}, {"10", 0}, {"7", 2}, {"9", 0}}));
}

TEST(PaperValues, Organism1HasOnlyABackBranch) {
  const Branches b = branches("BBBB00RBBLB00RB0000000");
  EXPECT_EQ(b[0], "BBBB00RBBLB00RB0000000");
  EXPECT_FALSE(b[1].has_value());
  EXPECT_FALSE(b[2].has_value());
}

TEST(PaperValues, Organism2SequenceAndNodeLists) {
  const Shape shape = *library_shape("organism2");
  EXPECT_EQ(shape.tree.sequence(), "BBBLB00RB00000LB00RB00");
  EXPECT_EQ(sorted_names(shape.tree),
            (std::vector<std::string>{"2", "5", "6", "7", "10", "11", "9", "8", "3", "4", "1", "0"}));
  EXPECT_EQ(recruitment_names(shape.tree), (Pairs{{"2", 0}, {"5", 0}, {"6", 0}, {"7", 1}, {"10", 0}, {"7", 2},
                                                  {"9", 0}, {"2", 1}, {"3", 0}, {"2", 2}, {"1", 0}}));
}

TEST(PaperValues, Organism2Branches) {
  const Branches b = branches("BBBLB00RB00000LB00RB00");
  EXPECT_EQ(b[static_cast<int>(Side::Back)], "BBBLB00RB00000");
  EXPECT_EQ(b[static_cast<int>(Side::Left)], "LB00");
  EXPECT_EQ(b[static_cast<int>(Side::Right)], "RB00");
}

// What each robot of organism 2 is handed when it docks (paper §4.3).
TEST(PaperValues, Organism2HandOverSequences) {
  const Shape shape = *library_shape("organism2");
  const Tree& tree = shape.tree;
  auto received = [&](const char* name) { return tree.subtree_sequence(*tree.find_by_name(name)); };
  EXPECT_EQ(handover_sequence("BBBLB00RB00000"), "BBLB00RB0000");
  EXPECT_EQ(received("5"), "BBLB00RB0000");
  EXPECT_EQ(received("6"), "BLB00RB000");
  EXPECT_EQ(received("7"), "LB00RB00");
  EXPECT_EQ(received("9"), "B0");
  EXPECT_EQ(received("10"), "B0");
  EXPECT_EQ(received("11"), "");
  EXPECT_EQ(received("1"), "B0");
  EXPECT_EQ(received("3"), "B0");
  EXPECT_EQ(handover_sequence("LB00"), "B0");
  EXPECT_EQ(handover_sequence("B0"), "");
}

TEST(PaperValues, MisprintedBackBranchIsRejected) {
  try {
    parse_sequence("BBBLB00RB000000");
    FAIL() << "the paper's 15-symbol back branch must not parse";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.column(), 15u);
    EXPECT_STREQ(e.what(), "unbalanced '0' at column 15: no open branch to close");
  }
}

}  // namespace
}  // namespace morphcheck::organisms
