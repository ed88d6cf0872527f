#pragma once
// A plain-text picture of an organism on the grid, north up, for terminals,
// logs and counterexample traces.

#include <cstdint>
#include <string>
#include <string_view>

#include "morphcheck/organisms/grid.hpp"
#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::organisms {

struct AsciiOptions {
  std::uint32_t present = ~std::uint32_t{0};  // bit i: robot i is drawn (a growing organism shows its docked robots)
  bool legend = true;                         // a line explaining the marks
};

/// Each robot is its display name followed by an arrow pointing where its
/// front face looks (^ north, > east, v south, < west); "##" is the power
/// socket; '-' and '|' join docked faces; '.' is a free cell. Robots that
/// share a cell (a non-embeddable shape) are drawn as "!!".
std::string draw_ascii(const Tree& tree, const Layout& layout, const AsciiOptions& options = {});

/// The arrow for a heading: '^', '>', 'v' or '<'.
char heading_arrow(Heading heading);
/// "north", "east", "south" or "west".
std::string_view heading_name(Heading heading);

}  // namespace morphcheck::organisms
