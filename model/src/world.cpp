#include "morphcheck/model/world.hpp"

#include <algorithm>

namespace morphcheck::model {

std::string_view to_string(WorldKind w) { return w == WorldKind::Exclusive ? "exclusive" : "permissive"; }

std::optional<WorldKind> parse_world(std::string_view word) {
  if (word == "exclusive") return WorldKind::Exclusive;
  if (word == "permissive") return WorldKind::Permissive;
  return std::nullopt;
}

std::string_view to_string(Spot s) {
  switch (s) {
    case Spot::Away: return "away";
    case Spot::Approach: return "approach cell";
    case Spot::DockingPosition: return "docking position";
  }
  return "?";
}

World::World(WorldKind kind, const std::vector<organisms::SiteGeometry>& sites, bool stalled_keep_cell)
    : kind_(kind), stalled_keep_cell_(stalled_keep_cell) {
  auto id_of = [&](organisms::Cell c) {
    const auto it = std::find(cells_.begin(), cells_.end(), c);
    if (it != cells_.end()) return static_cast<int>(it - cells_.begin());
    cells_.push_back(c);
    return static_cast<int>(cells_.size() - 1);
  };
  for (const organisms::SiteGeometry& g : sites) {
    cell_.push_back(id_of(g.approach));
    cell_.push_back(id_of(g.cell));
  }
  obstructs_.assign(cell_.size(), 0);
  for (std::size_t body = 0; body < cell_.size(); ++body) {
    for (std::size_t t = 0; t < sites.size(); ++t) {
      if (cell_[t * 2] == cell_[body] || cell_[t * 2 + 1] == cell_[body]) obstructs_[body] |= std::uint64_t{1} << t;
    }
  }
}

std::optional<organisms::Cell> World::cell(int s, Spot spot) const {
  if (!has_bodies() || spot == Spot::Away) return std::nullopt;
  return cells_[static_cast<std::size_t>(cell_[index(s, spot)])];
}

}  // namespace morphcheck::model
