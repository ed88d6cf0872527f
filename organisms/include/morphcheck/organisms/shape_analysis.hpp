#pragma once
// The geometric pre-analysis of a shape (docs/shapes.md, "The pre-analysis"):
// can the organism be grown on the grid at all, and in which docking orders
// does every robot find its site open when its turn comes? The protocol
// models take these verdicts as given: a shape that no order can finish is a
// geometric dead end, not a protocol bug.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "morphcheck/organisms/grid.hpp"
#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::organisms {

/// Why a shape is not embeddable: the first robot (pre-order) that lands on
/// a cell already taken, and what took it.
struct Collision {
  NodeId robot = kNoNode;             // the later robot, in pre-order
  std::optional<NodeId> other;        // the robot already there; nullopt: the socket
  Cell cell;
};

enum class ClosureCause : std::uint8_t {
  ApproachTaken,                      // a robot stands on the approach cell
  ApproachIsSocket,                   // the approach cell is the power socket
  WalledIn,                           // the approach cell is free but cut off from the floor
};

/// A site found closed when its robot was to dock there.
struct SiteClosure {
  NodeId child = kNoNode;             // the robot that cannot dock
  NodeId recruiter = kNoNode;         // its parent, whose face is the site
  Side side = Side::Back;             // that face
  SiteGeometry site;
  ClosureCause cause = ClosureCause::WalledIn;
  std::vector<NodeId> blockers;       // robots on the approach cell or bordering the walled-in region
  bool socket_blocks = false;         // the socket is the approach cell or part of the wall
  std::vector<NodeId> docked;         // a smallest set of docked robots (parent-closed) that closes it
};

struct AnalysisOptions {
  GridOptions grid{};                 // socket on or off
  bool explain = true;                // compute SiteClosure details (costs a search); off for sweeps
  std::size_t max_downsets = std::size_t{1} << 22;  // bound on sets of docked robots one search visits
};

struct ShapeAnalysis {
  bool embeddable = false;
  std::optional<Collision> collision;              // set exactly when !embeddable
  /// (a) Single entry: robots dock in sortedNodeList order (pre-order), and
  /// each finds its site open.
  bool single_entry_open = false;
  /// (b) Multiple entries: every parent-first order keeps every site open.
  bool multiple_entries_open = false;
  /// (c) At least one parent-first order keeps every site open. nullopt when
  /// the search hit max_downsets first (undecided, never guessed).
  std::optional<bool> some_order_open = false;
  std::optional<SiteClosure> single_entry_closure;     // explain && embeddable && !(a)
  std::optional<SiteClosure> multiple_entries_closure; // explain && embeddable && !(b)
  std::size_t downsets_explored = 0;               // work done by the (c) search
};

/// Runs the three checks. Sites are judged with Occupancy::site_open.
///
/// (b) uses that sites only ever close as robots arrive (occupied cells stay
/// occupied and the bounding box only grows), so the worst moment for a
/// robot's site is when every robot outside its own subtree has docked: one
/// check per robot decides (b) exactly. (c) is a depth-first search over the
/// parent-closed sets of docked robots, memoised on their bitmask; a set is
/// dropped as soon as any robot still to come has a closed site, since it
/// will stay closed.
ShapeAnalysis analyse_shape(const Tree& tree, const AnalysisOptions& options = {});

/// One line for a person, using display names, e.g. "robot 4 cannot dock at
/// the back face of robot 3: its approach cell (0,-5) is walled in by robots
/// 1, 6 (robots 0 1 2 3 6 docked)".
std::string describe(const SiteClosure& closure, const Tree& tree);
std::string describe(const Collision& collision, const Tree& tree);
std::string_view cause_name(ClosureCause cause);  // "approach-taken", "approach-is-socket", "walled-in"

}  // namespace morphcheck::organisms
