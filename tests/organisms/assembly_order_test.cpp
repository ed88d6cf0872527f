// Assembly orders (organisms/assembly_order.hpp): Z3's answer agrees with
// the geometric pre-analysis on every shape up to 7 robots, a found order
// keeps every site open, and bad order files are refused with their line
// and column.

#include <gtest/gtest.h>

#include <string>

#include "morphcheck/organisms/assembly_order.hpp"
#include "morphcheck/organisms/enumerate.hpp"
#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/organisms/shape_analysis.hpp"

namespace morphcheck::organisms {
namespace {

TEST(AssemblyOrder, SynthesisAgreesWithThePreAnalysisUpToSevenRobots) {
  std::size_t shapes = 0, with_order = 0, without = 0, not_embeddable = 0;
  for (std::size_t n = 1; n <= 7; ++n) {
    for_each_tree(n, [&](const Tree& tree, std::string_view sequence) {
      ++shapes;
      AnalysisOptions options;
      options.explain = false;
      const ShapeAnalysis a = analyse_shape(tree, options);
      const OrderSynthesis s = synthesize_order(tree);
      EXPECT_EQ(s.embeddable, a.embeddable) << sequence;
      EXPECT_TRUE(a.some_order_open.has_value()) << sequence;
      EXPECT_EQ(s.order.has_value(), a.some_order_open.value_or(!s.order)) << sequence;
      if (s.order) {
        EXPECT_EQ(order_problem(tree, *s.order), std::nullopt) << sequence;
        EXPECT_EQ(first_closed_site(Layout(tree), *s.order), std::nullopt) << sequence;
        ++with_order;
      } else if (s.embeddable) {
        ++without;
      } else {
        ++not_embeddable;
      }
      return true;
    });
  }
  EXPECT_EQ(shapes, 1u + 3 + 12 + 55 + 273 + 1428 + 7752);
  EXPECT_EQ(with_order + without + not_embeddable, shapes);
  EXPECT_GT(without, 0u);  // the search is not vacuous: some shapes have no order
}

TEST(AssemblyOrder, OrderFileRoundTrips) {
  const Tree tree = parse_sequence("BB0L00");
  const AssemblyOrder order{0, 1, 3, 2};
  const std::string text = order_file_text(tree, order);
  EXPECT_EQ(text,
            "# The order in which robots join (each after its parent): morphcheck shape --synthesize-order\n"
            "morphcheck-order 1\nshape BB0L00\norder 0 1 3 2\n");
  EXPECT_EQ(parse_order_file(text, "o.order", tree), order);
}

void expect_error(const std::string& text, const std::string& message) {
  const Tree tree = parse_sequence("BB0L00");
  try {
    parse_order_file(text, "bad.order", tree);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const OrderFileError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(AssemblyOrder, BadOrderFilesNameLineAndColumn) {
  expect_error("", "bad.order:1:1: error: empty order file: expected 'morphcheck-order 1'");
  expect_error("morphcheck-order 2\n", "bad.order:1:18: error: unsupported version '2': expected 1");
  expect_error("morphcheck-order 1\nshape B0\norder 0 1\n",
               "bad.order:2:7: error: the order is for shape 'B0', not for the shape checked ('BB0L00')");
  expect_error("morphcheck-order 1\nshape BB0L00\norder 0 1 9 2\n",
               "bad.order:3:11: error: unknown robot '9': the shape has robots 0 to 3 (or their names)");
  expect_error("morphcheck-order 1\nshape BB0L00\norder 0 2 1 3\n",
               "bad.order:3:9: error: robot 2 comes before its parent 1");
  expect_error("morphcheck-order 1\nshape BB0L00\norder 1 0 2 3\n", "bad.order:3:7: error: the seed 0 must come first");
  expect_error("morphcheck-order 1\nshape BB0L00\norder 0 1 1 2\n", "bad.order:3:11: error: robot 1 appears twice");
  expect_error("morphcheck-order 1\nshape BB0L00\norder 0 1 3\n",
               "bad.order:3:12: error: the order names 3 of the shape's 4 robots (robot 2 is missing)");
  expect_error("morphcheck-order 1\nshape BB0L00\n", "bad.order:2:1: error: missing 'order <robot> ...' line");
  expect_error("# comment\n\n  morphcheck-order 1 # c\nshape BB0L00\norder 0 1 2 3\norder 0\n",
               "bad.order:6:1: error: unexpected text after the order");
  // Found by fuzz_order (issue 27): the message quotes the file, control bytes included; they are escaped.
  expect_error("morphcheck-order 1\nshape LL\x15" "0R00\norder 0 1\n",
               "bad.order:2:7: error: the order is for shape 'LL\\x150R00', not for the shape checked ('BB0L00')");
  expect_error("morphcheck-order 1\nshape BB0L00\norder 0 \x1b[2J\n",
               "bad.order:3:9: error: unknown robot '\\x1b[2J': the shape has robots 0 to 3 (or their names)");
}

}  // namespace
}  // namespace morphcheck::organisms
