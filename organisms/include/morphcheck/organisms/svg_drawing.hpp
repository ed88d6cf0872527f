#pragma once
// A vector picture of an organism for papers and slides: robots as squares
// with their front face marked, the docking joints, the socket, the names.

#include <string>

#include "morphcheck/organisms/grid.hpp"
#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::organisms {

struct SvgOptions {
  double cell = 48.0;                 // grid pitch in SVG units (a robot's 8 cm)
  bool names = true;                  // write each robot's display name
  bool legend = true;                 // a legend below the drawing (seed, robot, front face, joint, socket)
  std::string title;                  // <title> of the picture; empty: none
};

/// A standalone SVG document, north up, self-contained (no external CSS).
std::string draw_svg(const Tree& tree, const Layout& layout, const SvgOptions& options = {});

}  // namespace morphcheck::organisms
