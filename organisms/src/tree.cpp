#include "morphcheck/organisms/tree.hpp"

#include <set>
#include <stdexcept>

namespace morphcheck::organisms {

char side_symbol(Side side) {
  switch (side) {
    case Side::Back: return 'B';
    case Side::Left: return 'L';
    case Side::Right: return 'R';
  }
  return '?';
}

std::string_view side_name(Side side) {
  switch (side) {
    case Side::Back: return "back";
    case Side::Left: return "left";
    case Side::Right: return "right";
  }
  return "?";
}

Tree::Tree() : nodes_(1) {}

int Tree::child_count(NodeId id) const {
  int count = 0;
  for (NodeId c : nodes_.at(id).child) count += (c != kNoNode) ? 1 : 0;
  return count;
}

int Tree::depth(NodeId id) const {
  int d = 0;
  for (NodeId n = id; nodes_.at(n).parent != kNoNode; n = nodes_[n].parent) ++d;
  return d;
}

std::string Tree::display_name(NodeId id) const {
  const Node& n = nodes_.at(id);
  return n.name.empty() ? std::to_string(id) : n.name;
}

void Tree::set_names(const std::vector<std::string>& names) {
  if (names.size() != nodes_.size()) {
    throw std::invalid_argument("expected " + std::to_string(nodes_.size()) + " node names, got " +
                                std::to_string(names.size()));
  }
  std::set<std::string> seen;
  for (const std::string& name : names) {
    if (name.empty()) throw std::invalid_argument("a node name is empty");
    if (!seen.insert(name).second) throw std::invalid_argument("node name '" + name + "' appears twice");
  }
  for (std::size_t i = 0; i < names.size(); ++i) nodes_[i].name = names[i];
}

bool Tree::has_names() const {
  for (const Node& n : nodes_) if (!n.name.empty()) return true;
  return false;
}

std::optional<NodeId> Tree::find_by_name(std::string_view name) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (display_name(static_cast<NodeId>(i)) == name) return static_cast<NodeId>(i);
  }
  return std::nullopt;
}

std::string Tree::sequence() const { return subtree_sequence(root()); }

std::string Tree::subtree_sequence(NodeId id) const {
  std::string out;
  for (NodeId c : nodes_.at(id).child) {
    if (c != kNoNode) append_sequence(c, out);
  }
  return out;
}

void Tree::append_sequence(NodeId id, std::string& out) const {
  out.push_back(side_symbol(nodes_[id].side_in_parent));
  for (NodeId c : nodes_[id].child) {
    if (c != kNoNode) append_sequence(c, out);
  }
  out.push_back('0');
}

NodeId Tree::add_child(NodeId parent, Side side) {
  Node& p = nodes_.at(parent);
  if (p.child[static_cast<int>(side)] != kNoNode) throw std::logic_error("child slot already taken");
  const auto id = static_cast<NodeId>(nodes_.size());
  nodes_.push_back(Node{parent, side, {kNoNode, kNoNode, kNoNode}, {}});
  nodes_[parent].child[static_cast<int>(side)] = id;
  return id;
}

bool operator==(const Tree& a, const Tree& b) {
  if (a.nodes_.size() != b.nodes_.size()) return false;
  for (std::size_t i = 0; i < a.nodes_.size(); ++i) {
    if (a.nodes_[i].parent != b.nodes_[i].parent || a.nodes_[i].child != b.nodes_[i].child) return false;
  }
  return true;
}

}  // namespace morphcheck::organisms
