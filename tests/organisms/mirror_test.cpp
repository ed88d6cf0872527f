// The mirror image of a shape: left and right swapped at every node,
// renumbered in pre-order; twice is the shape itself.

#include <gtest/gtest.h>

#include "morphcheck/organisms/enumerate.hpp"
#include "morphcheck/organisms/mirror.hpp"
#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/organisms/shape_analysis.hpp"

namespace morphcheck::organisms {
namespace {

TEST(Mirror, SwapsLeftAndRightAtEveryNode) {
  EXPECT_EQ(mirror_image(parse_sequence("L0")).sequence(), "R0");
  EXPECT_EQ(mirror_image(parse_sequence("B0")).sequence(), "B0");
  EXPECT_EQ(mirror_image(parse_sequence("LB00R0")).sequence(), "L0RB00");
  EXPECT_EQ(mirror_image(parse_sequence("BLB00R00")).sequence(), "BL0RB000");
  EXPECT_EQ(mirror_image(parse_sequence("L0R0")).sequence(), "L0R0");  // its own mirror image
  EXPECT_EQ(mirror_image(Tree()).sequence(), "");
}

TEST(Mirror, IsAnInvolutionThatKeepsWhatTheGeometrySays) {
  int own = 0;
  int shapes = 0;
  for (std::size_t n = 1; n <= 6; ++n) {
    for_each_tree(n, [&](const Tree& t, std::string_view seq) {
      const Tree m = mirror_image(t);
      EXPECT_EQ(m.size(), t.size()) << seq;
      EXPECT_EQ(mirror_image(m).sequence(), seq);
      own += m.sequence() == seq ? 1 : 0;
      ++shapes;
      // The grid and the socket are symmetric about the seed's axis.
      AnalysisOptions quick;
      quick.explain = false;
      const ShapeAnalysis a = analyse_shape(t, quick);
      const ShapeAnalysis b = analyse_shape(m, quick);
      EXPECT_EQ(a.embeddable, b.embeddable) << seq;
      EXPECT_EQ(a.multiple_entries_open, b.multiple_entries_open) << seq;
      return true;
    });
  }
  // Every tree of up to 6 robots with at most three children per node, and
  // those that are their own mirror image (the rest come in pairs).
  EXPECT_EQ(shapes, 1 + 3 + 12 + 55 + 273 + 1428);
  EXPECT_EQ((shapes - own) % 2, 0);
  EXPECT_GT(own, 0);
}

}  // namespace
}  // namespace morphcheck::organisms
