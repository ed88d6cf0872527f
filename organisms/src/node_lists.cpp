#include "morphcheck/organisms/node_lists.hpp"

namespace morphcheck::organisms {

namespace {

// Listing 1 of the paper: a pre-order walk, children in the order back,
// left, right; each visited child is recruited by its parent on its side.
void walk(const Tree& tree, NodeId id, std::vector<NodeId>& sorted, std::vector<Recruitment>& recruits) {
  sorted.push_back(id);
  for (Side side : kAllSides) {
    const NodeId c = tree.child(id, side);
    if (c == kNoNode) continue;
    recruits.push_back({id, side});
    walk(tree, c, sorted, recruits);
  }
}

}  // namespace

std::vector<NodeId> sorted_node_list(const Tree& tree) {
  std::vector<NodeId> sorted;
  std::vector<Recruitment> recruits;
  walk(tree, Tree::root(), sorted, recruits);
  return sorted;
}

std::vector<Recruitment> recruitment_node_list(const Tree& tree) {
  std::vector<NodeId> sorted;
  std::vector<Recruitment> recruits;
  walk(tree, Tree::root(), sorted, recruits);
  return recruits;
}

}  // namespace morphcheck::organisms
