#pragma once
// Assembly orders: the order in which robots join the organism (each after
// its parent), whether it keeps every robot's site open when its turn
// comes, its synthesis with Z3 (or a proof that none exists), and the order
// file that hands one to the single-entry strategy (`check --order`).

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "morphcheck/organisms/grid.hpp"
#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::organisms {

/// Every node once, the seed first, each parent before its children.
using AssemblyOrder = std::vector<NodeId>;

/// Why `order` is not an assembly order of `tree`, or nullopt if it is.
std::optional<std::string> order_problem(const Tree& tree, const AssemblyOrder& order);

/// The first robot of `order` whose site is closed when its turn comes (the
/// robots before it docked), or nullopt when every site is open in turn.
std::optional<NodeId> first_closed_site(const Layout& layout, const AssemblyOrder& order);

struct OrderSynthesis {
  bool embeddable = false;
  std::optional<AssemblyOrder> order;  // a parent-first order keeping every site open; nullopt: none exists
  int rounds = 0;                      // solver calls (each refuted order adds a lemma)
  std::size_t lemmas = 0;
};

/// Asks Z3 for an order in which every site is open when its robot docks:
/// integer positions, the seed at 0, parent before child, all distinct;
/// every order Z3 proposes is checked on the grid, and a closed site adds
/// the lemma "not every robot of this (minimised) docked set before this
/// robot", valid for every order since sites only close as robots arrive.
/// Unsat: no order exists. A shape that does not embed has none.
OrderSynthesis synthesize_order(const Tree& tree, const GridOptions& grid = {});

// --- order files ------------------------------------------------------------

inline constexpr const char* kOrderFormat = "morphcheck-order";
inline constexpr int kOrderVersion = 1;

/// An order file that cannot be read: what() is "file:line:column: error: message".
class OrderFileError : public std::runtime_error {
 public:
  OrderFileError(const std::string& file, std::size_t line, std::size_t column, const std::string& message);
};

/// The text of an order file:
///   morphcheck-order 1
///   shape <the shape's symbol sequence>
///   order <display names, in order>
/// ('#' starts a comment; blank lines are ignored).
std::string order_file_text(const Tree& tree, const AssemblyOrder& order);

/// Reads an order file for `tree`; throws OrderFileError naming the line
/// and column of a wrong version, another shape, an unknown or repeated
/// node, a child before its parent, or a missing node.
AssemblyOrder parse_order_file(std::string_view text, const std::string& file, const Tree& tree);

}  // namespace morphcheck::organisms
