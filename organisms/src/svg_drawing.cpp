#include "morphcheck/organisms/svg_drawing.hpp"

#include "morphcheck/organisms/text_escape.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace morphcheck::organisms {

namespace {

// The legend below the drawing: what each mark means, in a fixed size
// (px) whatever the grid pitch, so that a small organism's legend reads too.
constexpr double kLegendWidth = 240;
constexpr double kLegendRow = 17;

double legend_height(bool socket) { return (socket ? 5 : 4) * kLegendRow + 10; }

std::string legend(double top, bool socket) {
  std::string out = fmt::format("  <g class=\"legend\" font-size=\"11\" transform=\"translate(8 {:.1f})\">\n", top + 4);
  double y = 0;
  auto item = [&](const std::string& mark, const char* words) {
    out += fmt::format("    <g transform=\"translate(0 {:.1f})\">{}<text x=\"26\" y=\"11\">{}</text></g>\n", y, mark, words);
    y += kLegendRow;
  };
  item("<rect x=\"2\" y=\"1\" width=\"14\" height=\"14\" rx=\"2\" fill=\"#ffe9a8\" stroke=\"#222\"/>", "the seed");
  item("<rect x=\"2\" y=\"1\" width=\"14\" height=\"14\" rx=\"2\" fill=\"#cfe3f7\" stroke=\"#222\"/>", "a robot, by name");
  item("<rect x=\"2\" y=\"1\" width=\"14\" height=\"14\" fill=\"#cfe3f7\" stroke=\"#222\"/><path d=\"M13 3 V13\" "
       "stroke=\"#c0392b\" stroke-width=\"3\" stroke-linecap=\"round\"/>",
       "its front face (the heading)");
  item("<path d=\"M0 8 H20\" stroke=\"#222\" stroke-width=\"5\"/>", "a docking joint (child to parent)");
  if (socket) {
    item("<rect x=\"2\" y=\"1\" width=\"14\" height=\"14\" fill=\"#d9d9d9\" stroke=\"#555\" stroke-dasharray=\"4 3\"/>",
         "the socket the seed docks to");
  }
  return out + "  </g>\n";
}

}  // namespace

std::string draw_svg(const Tree& tree, const Layout& layout, const SvgOptions& options) {
  const bool socket = layout.options().socket;
  Cell lo = layout.placement(0).cell;
  Cell hi = lo;
  auto extend = [&](Cell c) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y)};
  };
  for (const Placement& p : layout.placements()) extend(p.cell);
  if (socket) extend(kSocketCell);

  const double s = options.cell;
  const double margin = s / 4;
  const double gap = s / 8;                 // between neighbouring robots, where the joints show
  const double side = s - gap;
  const double drawing_height = (hi.y - lo.y + 1) * s + 2 * margin;
  const double width = std::max((hi.x - lo.x + 1) * s + 2 * margin, options.legend ? kLegendWidth : 0.0);
  const double height = drawing_height + (options.legend ? legend_height(socket) : 0.0);
  // Centre of a cell in SVG coordinates (y grows downwards there).
  auto cx = [&](Cell c) { return margin + (c.x - lo.x + 0.5) * s; };
  auto cy = [&](Cell c) { return margin + (hi.y - c.y + 0.5) * s; };

  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.1f}\" height=\"{1:.1f}\" viewBox=\"0 0 {0:.1f} {1:.1f}\" "
      "font-family=\"Helvetica, Arial, sans-serif\">\n",
      width, height);
  if (!options.title.empty()) out += fmt::format("  <title>{}</title>\n", escape_xml(options.title));
  out += fmt::format("  <rect width=\"{:.1f}\" height=\"{:.1f}\" fill=\"white\"/>\n", width, height);

  if (socket) {
    out += fmt::format(
        "  <rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#d9d9d9\" stroke=\"#555\" "
        "stroke-dasharray=\"4 3\"/>\n",
        cx(kSocketCell) - side / 2, cy(kSocketCell) - side / 2, side, side);
  }

  // Joints first, so the robots are drawn over their ends: each child's front
  // face meets a parent face (the seed's meets the socket).
  auto joint = [&](Cell a, Cell b) {
    out += fmt::format("  <line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#222\" "
                       "stroke-width=\"{:.1f}\" stroke-linecap=\"butt\"/>\n",
                       cx(a), cy(a), cx(b), cy(b), s / 6);
  };
  if (socket) joint(layout.placement(0).cell, kSocketCell);
  for (NodeId id = 1; id < tree.size(); ++id) {
    joint(layout.placement(tree.node(id).parent).cell, layout.placement(id).cell);
  }

  // The socket's label after its joint, in the half of the socket away
  // from the seed (the joint runs from the seed's centre to the socket's).
  if (socket) {
    out += fmt::format("  <text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"{:.1f}\" text-anchor=\"middle\" "
                       "dominant-baseline=\"central\" fill=\"#555\">socket</text>\n",
                       cx(kSocketCell), cy(kSocketCell) - side / 4 - s / 20, s / 5);
  }

  for (NodeId id = 0; id < tree.size(); ++id) {
    const Placement& p = layout.placement(id);
    const double x = cx(p.cell);
    const double y = cy(p.cell);
    const bool seed = id == 0;
    out += fmt::format(
        "  <rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" rx=\"{:.1f}\" fill=\"{}\" "
        "stroke=\"#222\" stroke-width=\"1.5\"/>\n",
        x - side / 2, y - side / 2, side, side, s / 16, seed ? "#ffe9a8" : "#cfe3f7");
    // The front face: a thick bar along the edge the heading points to.
    const double hx = p.heading.x;
    const double hy = -p.heading.y;  // SVG y is flipped
    const double inset = s / 14;
    const double fx = x + hx * (side / 2 - inset);
    const double fy = y + hy * (side / 2 - inset);
    const double half = side / 2 - 2 * inset;
    out += fmt::format("  <line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#c0392b\" "
                       "stroke-width=\"{:.1f}\" stroke-linecap=\"round\"/>\n",
                       fx - hy * half, fy + hx * half, fx + hy * half, fy - hx * half, s / 12);
    if (options.names) {
      out += fmt::format("  <text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"{:.1f}\" text-anchor=\"middle\" "
                         "dominant-baseline=\"central\">{}</text>\n",
                         x, y, s / 3, escape_xml(tree.display_name(id)));
    }
  }
  if (options.legend) out += legend(drawing_height, socket);
  out += "</svg>\n";
  return out;
}

}  // namespace morphcheck::organisms
