#pragma once
// The organism on the square grid (docs/shapes.md): cells, headings, the power
// socket, embeddability, sites and the open-site rule.

#include <compare>
#include <cstdint>
#include <optional>
#include <vector>

#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::organisms {

struct Cell {
  int x = 0;
  int y = 0;
  friend auto operator<=>(const Cell&, const Cell&) = default;
  Cell operator+(Cell o) const { return {x + o.x, y + o.y}; }
  Cell operator-(Cell o) const { return {x - o.x, y - o.y}; }
};

/// A unit heading, the direction a robot's front face points to.
using Heading = Cell;
inline constexpr Heading kNorth{0, 1};
/// h turned 90 degrees counter-clockwise.
inline constexpr Heading turn_left(Heading h) { return {-h.y, h.x}; }
inline constexpr Heading opposite(Heading h) { return {-h.x, -h.y}; }

struct GridOptions {
  bool socket = true;                 // the power socket occupies (0, 1)
};
inline constexpr Cell kSocketCell{0, 1};

/// Where a node's child on a side sits, and which way it faces.
struct Placement {
  Cell cell;
  Heading heading;
};
Placement child_placement(Placement parent, Side side);

/// A face that must receive a child: the child's cell and the approach cell
/// a free robot drives forwards from (a = 2c - p).
struct SiteGeometry {
  Cell cell;
  Cell approach;
};
SiteGeometry site_geometry(Placement parent, Side side);

/// Cells and headings of every node of a tree, seed at (0, 0) facing north.
class Layout {
 public:
  Layout(const Tree& tree, GridOptions options = {});

  const Placement& placement(NodeId id) const { return placements_.at(id); }
  const std::vector<Placement>& placements() const { return placements_; }
  const GridOptions& options() const { return options_; }
  /// No two robots, and no robot and the socket, share a cell.
  bool embeddable() const { return !first_collision_.has_value(); }
  /// When not embeddable: the first node (pre-order) that lands on a taken cell.
  std::optional<NodeId> first_collision() const { return first_collision_; }
  /// The geometry of the site where node `child` docks (child != root).
  SiteGeometry site_of(NodeId child) const;

 private:
  std::vector<Placement> placements_;
  GridOptions options_;
  std::optional<NodeId> first_collision_;
};

/// Occupied cells of a growing organism (robots and, optionally, the socket)
/// on a bounded box; answers the open-site question of docs/shapes.md.
class Occupancy {
 public:
  /// An empty grid that will hold cells inside `bounds_min`..`bounds_max`.
  Occupancy(Cell bounds_min, Cell bounds_max, bool socket);
  /// Grid big enough for every placement of a layout, plus a margin.
  static Occupancy for_layout(const Layout& layout);

  void occupy(Cell cell);
  bool occupied(Cell cell) const;
  /// The site is open: its cell and approach cell are free, and the approach
  /// cell is joined through free 4-neighbour cells other than the site cell
  /// to outside the occupied cells' bounding box grown by one.
  bool site_open(const SiteGeometry& site) const;
  /// When the site's cells are free but the approach cell is walled in: the
  /// free cells reachable from it (inside the bounding box, never through the
  /// site cell), so a caller can name the robots around them. Empty when the
  /// site is open or when its cell or approach cell is occupied.
  std::vector<Cell> enclosure(const SiteGeometry& site) const;

 private:
  int index(Cell cell) const;
  bool inside(Cell cell) const;
  // Flood fill from the approach cell; true when it escapes the bounding box.
  // Fills `region` (when given) with the cells it reached.
  bool approach_escapes(const SiteGeometry& site, std::vector<Cell>* region) const;
  Cell min_;
  Cell max_;
  int width_;
  std::vector<std::uint8_t> cells_;
  Cell occ_min_{0, 0};                // bounding box of occupied cells
  Cell occ_max_{0, 0};
  bool any_ = false;
};

}  // namespace morphcheck::organisms
