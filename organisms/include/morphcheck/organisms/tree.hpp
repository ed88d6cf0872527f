#pragma once
// The organism as a tree of robots (docs/shapes.md): every edge joins a parent's
// back, left or right face to a child's front face; the root is the seed.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace morphcheck::organisms {

/// A parent face that can receive a child, numbered as in the paper's
/// recruitmentNodeList: 0 back, 1 left, 2 right.
enum class Side : std::uint8_t { Back = 0, Left = 1, Right = 2 };
inline constexpr int kSideCount = 3;
inline constexpr std::array<Side, kSideCount> kAllSides{Side::Back, Side::Left, Side::Right};

/// 'B', 'L' or 'R'.
char side_symbol(Side side);
/// "back", "left" or "right".
std::string_view side_name(Side side);

/// Index of a node: its position in the pre-order walk (back, left, right).
using NodeId = std::uint16_t;
inline constexpr NodeId kNoNode = 0xFFFF;

struct Node {
  NodeId parent = kNoNode;            // kNoNode only for the root
  Side side_in_parent = Side::Back;   // the parent's face this node docks onto
  std::array<NodeId, kSideCount> child{kNoNode, kNoNode, kNoNode};
  std::string name;                   // display name; "" means the pre-order number
};

/// A tree of robots with nodes numbered in pre-order (back, left, right), so
/// node 0 is the seed and every parent has a smaller id than its children.
class Tree {
 public:
  /// The seed alone.
  Tree();

  std::size_t size() const { return nodes_.size(); }
  std::size_t edge_count() const { return nodes_.size() - 1; }
  static constexpr NodeId root() { return 0; }
  const Node& node(NodeId id) const { return nodes_.at(id); }
  NodeId child(NodeId id, Side side) const { return nodes_.at(id).child[static_cast<int>(side)]; }
  int child_count(NodeId id) const;
  bool is_leaf(NodeId id) const { return child_count(id) == 0; }
  /// Depth of a node, the seed being at depth 0.
  int depth(NodeId id) const;

  /// The name a person sees: the given name, or the pre-order number.
  std::string display_name(NodeId id) const;
  /// Sets names for all nodes at once (pre-order); throws std::invalid_argument
  /// when the count is wrong or a name repeats.
  void set_names(const std::vector<std::string>& names);
  bool has_names() const;
  /// The node with this display name, if any.
  std::optional<NodeId> find_by_name(std::string_view name) const;

  /// The canonical symbol sequence (docs/shapes.md), e.g. "BB0R00" .
  std::string sequence() const;
  /// The sequence of the subtree rooted at id, as that robot would hold it.
  std::string subtree_sequence(NodeId id) const;

  /// Adds a child; nodes must be added in pre-order (used by the parser).
  NodeId add_child(NodeId parent, Side side);

  friend bool operator==(const Tree& a, const Tree& b);

 private:
  void append_sequence(NodeId id, std::string& out) const;
  std::vector<Node> nodes_;
};

}  // namespace morphcheck::organisms
