#include "morphcheck/organisms/ascii_drawing.hpp"

#include <algorithm>
#include <map>
#include <vector>

namespace morphcheck::organisms {

char heading_arrow(Heading h) {
  if (h == Heading{0, 1}) return '^';
  if (h == Heading{1, 0}) return '>';
  if (h == Heading{0, -1}) return 'v';
  return '<';
}

std::string_view heading_name(Heading h) {
  if (h == Heading{0, 1}) return "north";
  if (h == Heading{1, 0}) return "east";
  if (h == Heading{0, -1}) return "south";
  return "west";
}

namespace {

bool drawn(const AsciiOptions& options, NodeId id) { return id >= 32 || ((options.present >> id) & 1u) != 0; }

}  // namespace

std::string draw_ascii(const Tree& tree, const Layout& layout, const AsciiOptions& options) {
  const bool socket = layout.options().socket;
  // What stands on each cell: robot ids (two or more: a collision).
  std::map<Cell, std::vector<NodeId>> at;
  Cell lo = layout.placement(0).cell;
  Cell hi = lo;
  auto extend = [&](Cell c) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y)};
  };
  std::size_t width = 2;
  for (NodeId id = 0; id < tree.size(); ++id) {
    if (!drawn(options, id)) continue;
    const Cell c = layout.placement(id).cell;
    at[c].push_back(id);
    extend(c);
    width = std::max(width, tree.display_name(id).size() + 1);
  }
  if (socket) extend(kSocketCell);

  // Cells are `width` characters wide with one connector column between
  // them, and one connector row between grid rows.
  const auto cols = static_cast<std::size_t>(hi.x - lo.x + 1);
  const auto rows = static_cast<std::size_t>(hi.y - lo.y + 1);
  const std::size_t line_width = cols * (width + 1) - 1;
  std::vector<std::string> canvas(2 * rows - 1, std::string(line_width, ' '));
  auto column_of = [&](Cell c) { return static_cast<std::size_t>(c.x - lo.x) * (width + 1); };
  auto row_of = [&](Cell c) { return static_cast<std::size_t>(hi.y - c.y) * 2; };
  auto put = [&](Cell c, const std::string& token) {
    const std::size_t pad = (width - token.size()) / 2;
    canvas[row_of(c)].replace(column_of(c) + pad, token.size(), token);
  };
  // Draws the joint between two neighbouring cells.
  auto join = [&](Cell a, Cell b) {
    if (a.y == b.y) {
      canvas[row_of(a)][std::max(column_of(a), column_of(b)) - 1] = '-';
    } else {
      canvas[std::max(row_of(a), row_of(b)) - 1][column_of(a) + (width - 1) / 2] = '|';
    }
  };

  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) put({x, y}, ".");
  }
  if (socket) {
    put(kSocketCell, std::string(width, '#'));
    if (drawn(options, 0)) join(kSocketCell, layout.placement(0).cell);
  }
  for (const auto& [cell, ids] : at) {
    if (ids.size() > 1 || (socket && cell == kSocketCell)) {
      put(cell, "!!");
      continue;
    }
    const NodeId id = ids.front();
    put(cell, tree.display_name(id) + heading_arrow(layout.placement(id).heading));
  }
  for (NodeId id = 1; id < tree.size(); ++id) {
    const NodeId parent = tree.node(id).parent;
    if (drawn(options, id) && drawn(options, parent)) join(layout.placement(parent).cell, layout.placement(id).cell);
  }

  std::string out;
  for (std::string& line : canvas) {
    line.erase(line.find_last_not_of(' ') + 1);
    out += line;
    out += '\n';
  }
  if (options.legend) {
    out += "(name + arrow: a robot and where its front face points; ";
    out += socket ? "## the power socket; " : "";
    out += "- | docked faces; !! a cell claimed twice)\n";
  }
  return out;
}

}  // namespace morphcheck::organisms
