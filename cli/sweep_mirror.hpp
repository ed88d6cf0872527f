#pragma once
// Mirror twins in a sweep. Multiple entries treats left and right alike:
// every robot opens all its branch faces in one step, the grid, the
// open-site rule and the power socket are symmetric about the axis through
// the seed and the socket, and crosstalk and every fault are symmetric too.
// So a shape and its mirror image (organisms/mirror.hpp) have isomorphic
// state spaces: the same verdicts, state counts and shortest counterexample
// lengths (tests/checker/mirror_symmetry_test.cpp checks it shape by shape).
// A sweep searches the first of each pair in its shape list and gives the
// second its outcome. Single entry has no such symmetry: its recruitment
// order visits left branches before right ones.

#include <cstddef>
#include <optional>
#include <vector>

#include "morphcheck/checker/sweep.hpp"
#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::cli {

/// For each shape, the index of an earlier shape of the list that is its
/// mirror image (not itself), or nullopt.
std::vector<std::optional<std::size_t>> mirror_representatives(const std::vector<organisms::Tree>& shapes);

/// The strategy words whose sweeps may share results between mirror twins.
bool mirror_symmetric(const checker::SweepConfig& config);

/// `twin`'s outcome from its mirror image's: everything but its shape and
/// timing, with the reason saying where it comes from.
void take_mirror_outcome(const checker::SweepCase& representative, checker::SweepCase& twin);

}  // namespace morphcheck::cli
