// The ASCII and SVG pictures.

#include <gtest/gtest.h>

#include "morphcheck/organisms/ascii_drawing.hpp"
#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/organisms/svg_drawing.hpp"

namespace morphcheck::organisms {
namespace {

TEST(AsciiDrawing, CrossWithSocket) {
  const Tree tree = parse_sequence("B0L0R0");
  AsciiOptions options;
  options.legend = false;
  EXPECT_EQ(draw_ascii(tree, Layout(tree), options),
            ".  ## .\n"
            "   |\n"
            "2>-0^-3<\n"
            "   |\n"
            ".  1^ .\n");
}

TEST(AsciiDrawing, PartialOrganismAndNames) {
  Tree tree = parse_sequence("BB00");
  tree.set_names({"s", "m", "t"});
  AsciiOptions options;
  options.legend = false;
  options.present = 0b011;  // the tail has not docked yet
  EXPECT_EQ(draw_ascii(tree, Layout(tree), options),
            "##\n"
            "|\n"
            "s^\n"
            "|\n"
            "m^\n");
}

TEST(AsciiDrawing, HeadingMarksAndNames) {
  EXPECT_EQ(heading_arrow(Heading{0, 1}), '^');
  EXPECT_EQ(heading_arrow(Heading{-1, 0}), '<');
  EXPECT_EQ(heading_name(Heading{1, 0}), "east");
  EXPECT_EQ(heading_name(Heading{0, -1}), "south");
}

TEST(AsciiDrawing, CollisionsAreMarked) {
  const Tree tree = parse_sequence("LLL000");
  const std::string picture = draw_ascii(tree, Layout(tree));
  EXPECT_NE(picture.find("!!"), std::string::npos) << picture;
}

TEST(SvgDrawing, OneSquareAndFrontMarkPerRobotAndTheSocket) {
  Tree tree = parse_sequence("B0L0R0");
  tree.set_names({"seed", "b", "l", "r&"});
  SvgOptions options;
  options.title = "cross";
  const std::string whole = draw_svg(tree, Layout(tree), options);
  EXPECT_TRUE(whole.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_TRUE(whole.ends_with("</svg>\n"));
  // The legend comes last; the counts below are the drawing's.
  const std::size_t legend = whole.find("<g class=\"legend\"");
  ASSERT_NE(legend, std::string::npos);
  const std::string svg = whole.substr(0, legend);
  auto count = [&](std::string_view needle) {
    std::size_t n = 0;
    for (std::size_t i = svg.find(needle); i != std::string::npos; i = svg.find(needle, i + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("stroke=\"#c0392b\""), 4u);  // one front mark per robot
  EXPECT_EQ(count("<line"), 4u + 4u);           // front marks + 3 joints + the socket joint
  EXPECT_EQ(count(">socket</text>"), 1u);
  EXPECT_NE(svg.find(">r&amp;</text>"), std::string::npos);
  EXPECT_NE(svg.find("<title>cross</title>"), std::string::npos);
  // The socket's label is drawn after the joint that ends at the socket's
  // centre, and above that centre, so the joint does not cross it.
  EXPECT_GT(svg.find(">socket</text>"), svg.find("stroke=\"#222\" stroke-width=\"8.0\""));
  for (const char* words : {"the seed", "front face", "docking joint", "the socket"}) {
    EXPECT_NE(whole.find(words, legend), std::string::npos) << words;
  }
  options.legend = false;
  EXPECT_EQ(draw_svg(tree, Layout(tree), options).find("class=\"legend\""), std::string::npos);
}

}  // namespace
}  // namespace morphcheck::organisms
