#pragma once
// The mirror image of a shape across the axis through the seed and the power
// socket (north of the seed): every left child becomes a right child and
// every right child a left one. The grid, the open-site rule and the socket
// are symmetric about that axis, so a strategy that treats left and right
// alike (multiple entries) grows a shape and its mirror image the same way.

#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::organisms {

/// The mirrored tree, numbered afresh in pre-order (names are not kept).
Tree mirror_image(const Tree& tree);

}  // namespace morphcheck::organisms
