#pragma once
// Every tree of n robots, each exactly once, in a canonical order. Used by
// `morphcheck shapes`, by tests that sweep all small shapes, and by anything
// that wants to range over the whole design space of small organisms.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::organisms {

/// How many trees of `robots` robots exist when every node has a back, a left
/// and a right slot: the ternary-tree numbers C(3n, n) / (2n + 1), so
/// 1, 3, 12, 55, 273, 1428, 7752, 43263, 246675 for n = 1..9. Zero for n = 0;
/// throws std::overflow_error once the count passes 64 bits (n > 26).
std::uint64_t tree_count(std::size_t robots);

/// Calls `visit` with the sequence of every tree of `robots` robots (n >= 1),
/// in the canonical order: sequences sorted lexicographically with
/// B < L < R < 0 (so "BB00" before "B0L0" before "LB00"). The string is only
/// valid during the call. Returning false from `visit` stops the walk; the
/// function returns the number of sequences visited.
std::uint64_t for_each_sequence(std::size_t robots, const std::function<bool(std::string_view)>& visit);

/// As for_each_sequence, but hands over the parsed tree (pre-order ids, no
/// names) together with its sequence.
std::uint64_t for_each_tree(std::size_t robots,
                            const std::function<bool(const Tree&, std::string_view)>& visit);

/// All sequences of `robots` robots in canonical order; for small n only.
std::vector<std::string> all_sequences(std::size_t robots);

}  // namespace morphcheck::organisms
