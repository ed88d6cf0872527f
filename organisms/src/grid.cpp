#include "morphcheck/organisms/grid.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace morphcheck::organisms {

Placement child_placement(Placement parent, Side side) {
  const Heading h = parent.heading;
  const Heading l = turn_left(h);
  switch (side) {
    case Side::Back: return {parent.cell - h, h};
    case Side::Left: return {parent.cell + l, opposite(l)};
    case Side::Right: return {parent.cell - l, l};
  }
  throw std::logic_error("bad side");
}

SiteGeometry site_geometry(Placement parent, Side side) {
  const Cell c = child_placement(parent, side).cell;
  return {c, c + c - parent.cell};
}

Layout::Layout(const Tree& tree, GridOptions options) : options_(options) {
  placements_.resize(tree.size());
  placements_[0] = {{0, 0}, kNorth};
  std::set<Cell> taken{placements_[0].cell};
  if (options.socket) taken.insert(kSocketCell);
  // Pre-order ids: a parent is always placed before its children.
  for (NodeId id = 1; id < tree.size(); ++id) {
    const Node& n = tree.node(id);
    placements_[id] = child_placement(placements_[n.parent], n.side_in_parent);
    if (!taken.insert(placements_[id].cell).second && !first_collision_) first_collision_ = id;
  }
}

SiteGeometry Layout::site_of(NodeId child) const {
  if (child == 0 || child >= placements_.size()) throw std::out_of_range("site_of: not a child node");
  const Placement& p = placements_[child];
  // The parent's cell is one step along the child's heading.
  return {p.cell, p.cell - p.heading};
}

Occupancy::Occupancy(Cell bounds_min, Cell bounds_max, bool socket)
    : min_(bounds_min), max_(bounds_max), width_(bounds_max.x - bounds_min.x + 1),
      cells_(static_cast<std::size_t>(width_ * (bounds_max.y - bounds_min.y + 1)), 0) {
  if (socket) occupy(kSocketCell);
}

Occupancy Occupancy::for_layout(const Layout& layout) {
  Cell lo = kSocketCell;
  Cell hi = kSocketCell;
  for (const Placement& p : layout.placements()) {
    lo = {std::min(lo.x, p.cell.x), std::min(lo.y, p.cell.y)};
    hi = {std::max(hi.x, p.cell.x), std::max(hi.y, p.cell.y)};
  }
  // Approach cells lie two steps out and the search ring one more.
  const int margin = 4;
  return Occupancy({lo.x - margin, lo.y - margin}, {hi.x + margin, hi.y + margin}, layout.options().socket);
}

bool Occupancy::inside(Cell c) const { return c.x >= min_.x && c.y >= min_.y && c.x <= max_.x && c.y <= max_.y; }

int Occupancy::index(Cell c) const { return (c.y - min_.y) * width_ + (c.x - min_.x); }

void Occupancy::occupy(Cell cell) {
  if (!inside(cell)) throw std::out_of_range("Occupancy: cell outside the grid");
  cells_[static_cast<std::size_t>(index(cell))] = 1;
  if (!any_) {
    occ_min_ = occ_max_ = cell;
    any_ = true;
  } else {
    occ_min_ = {std::min(occ_min_.x, cell.x), std::min(occ_min_.y, cell.y)};
    occ_max_ = {std::max(occ_max_.x, cell.x), std::max(occ_max_.y, cell.y)};
  }
}

bool Occupancy::occupied(Cell cell) const {
  return inside(cell) && cells_[static_cast<std::size_t>(index(cell))] != 0;
}

bool Occupancy::site_open(const SiteGeometry& site) const {
  if (occupied(site.cell) || occupied(site.approach)) return false;
  return approach_escapes(site, nullptr);
}

std::vector<Cell> Occupancy::enclosure(const SiteGeometry& site) const {
  std::vector<Cell> region;
  if (occupied(site.cell) || occupied(site.approach)) return region;
  if (approach_escapes(site, &region)) region.clear();
  return region;
}

bool Occupancy::approach_escapes(const SiteGeometry& site, std::vector<Cell>* region) const {
  auto outside_box = [&](Cell c) {
    return !any_ || c.x < occ_min_.x || c.y < occ_min_.y || c.x > occ_max_.x || c.y > occ_max_.y;
  };
  if (outside_box(site.approach)) return true;
  // A local mark array keeps site_open const and safe to call from several
  // threads on one Occupancy.
  std::vector<std::uint8_t> seen(cells_.size(), 0);
  // Flood fill inside the bounding box from the approach cell; reaching any
  // cell outside it means the approach is joined to the open floor (every
  // cell just outside the box is free, and the one beyond it lies outside
  // the box grown by one, as docs/shapes.md words the rule).
  std::vector<Cell> stack{site.approach};
  seen[static_cast<std::size_t>(index(site.approach))] = 1;
  if (region) region->push_back(site.approach);
  constexpr Cell kSteps[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    for (Cell step : kSteps) {
      const Cell n = c + step;
      if (n == site.cell || occupied(n)) continue;
      if (outside_box(n)) return true;
      const auto i = static_cast<std::size_t>(index(n));
      if (seen[i]) continue;
      seen[i] = 1;
      stack.push_back(n);
      if (region) region->push_back(n);
    }
  }
  return false;
}

}  // namespace morphcheck::organisms
