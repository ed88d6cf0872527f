#include "morphcheck/organisms/mirror.hpp"

namespace morphcheck::organisms {

namespace {

Side mirrored(Side s) {
  switch (s) {
    case Side::Left: return Side::Right;
    case Side::Right: return Side::Left;
    case Side::Back: break;
  }
  return Side::Back;
}

/// Adds the mirror of `from`'s subtree under `to`, children in pre-order
/// (back, left, right of the mirrored tree) as Tree::add_child requires.
void copy_mirrored(const Tree& tree, NodeId from, Tree& out, NodeId to) {
  for (Side side : kAllSides) {
    const NodeId child = tree.child(from, mirrored(side));
    if (child == kNoNode) continue;
    copy_mirrored(tree, child, out, out.add_child(to, side));
  }
}

}  // namespace

Tree mirror_image(const Tree& tree) {
  Tree out;
  copy_mirrored(tree, Tree::root(), out, Tree::root());
  return out;
}

}  // namespace morphcheck::organisms
