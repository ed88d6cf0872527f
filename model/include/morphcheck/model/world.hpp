#pragma once
// The world the robots move in (docs/model-semantics.md, "The world", "bodies on the grid"): a layer
// of its own beside the protocol core. The protocol never reads it; the
// abstract model asks it which sensor events it can offer a robot, and what
// a lock does to the bodies around a site. Its laws are facts of physics.
//
// `exclusive` (the default): every body has a cell. Organism robots and the
// socket have theirs; a free robot in Alignment at site s stands in the
// approach cell a(s) (several may jostle there), one in Docking holds the
// docking position c(s) (only one body can); a robot that stalls keeps its
// cell until it has recovered (or, as an option, backs out of it at once);
// a dead robot keeps its cell for ever.
// Flocking and LocateBeacon robots are far away. `permissive`: free robots
// have no cells and nothing occludes (the world of the first checker).

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "morphcheck/organisms/grid.hpp"

namespace morphcheck::model {

enum class WorldKind : std::uint8_t { Exclusive, Permissive };
std::string_view to_string(WorldKind w);
std::optional<WorldKind> parse_world(std::string_view word);

/// Where a free robot's body is, relative to the site it belongs to.
enum class Spot : std::uint8_t { Away, Approach, DockingPosition };
std::string_view to_string(Spot s);

class World {
 public:
  World() = default;
  /// `stalled_keep_cell`: a stalled robot stays in its cell until it has
  /// recovered (the model's default), or backs out of it at once.
  World(WorldKind kind, const std::vector<organisms::SiteGeometry>& sites, bool stalled_keep_cell = true);

  WorldKind kind() const { return kind_; }
  bool has_bodies() const { return kind_ == WorldKind::Exclusive; }

  /// The spot a robot keeps when it stalls at `spot`: its cell (exclusive),
  /// or none (permissive: free robots have no cells).
  Spot spot_after_stall(Spot spot) const { return has_bodies() && stalled_keep_cell_ ? spot : Spot::Away; }

  /// The sites a body at `spot` of site s obstructs: nobody sees their
  /// beacon or becomes aligned there, and robots aligning there lose the
  /// beacon. A body in c(t) occludes t; a body in c(t) or a(t) of another
  /// site t blocks t. The live robots aligning at s itself (its crowd at
  /// a(s)) do not obstruct s; a dead one does.
  std::uint64_t obstructs(int s, Spot spot, bool dead) const {
    if (!has_bodies() || spot == Spot::Away) return 0;
    return obstructs_[index(s, spot)] & ~(spot == Spot::Approach && !dead ? std::uint64_t{1} << s : 0);
  }
  /// Whether a body at `spot` of site s stands in c(t), the cell a lock at t
  /// fills (it is then pushed out).
  bool in_docking_cell(int s, Spot spot, int t) const {
    return has_bodies() && spot != Spot::Away && cell_[index(s, spot)] == cell_[index(t, Spot::DockingPosition)];
  }
  /// The grid cell of a body, when it has one.
  std::optional<organisms::Cell> cell(int s, Spot spot) const;
  /// Two bodies share a cell (bodies of one site's crowd at a(s) may).
  bool same_cell(int s, Spot a, int t, Spot b) const {
    return has_bodies() && a != Spot::Away && b != Spot::Away && cell_[index(s, a)] == cell_[index(t, b)];
  }

 private:
  static std::size_t index(int s, Spot spot) { return static_cast<std::size_t>(s) * 2 + (spot == Spot::DockingPosition ? 1 : 0); }
  WorldKind kind_ = WorldKind::Permissive;
  bool stalled_keep_cell_ = true;
  std::vector<organisms::Cell> cells_;     // distinct cells, by id
  std::vector<int> cell_;                  // (site, spot) -> cell id
  std::vector<std::uint64_t> obstructs_;   // (site, spot) -> sites whose c or a is that cell
};

}  // namespace morphcheck::model
