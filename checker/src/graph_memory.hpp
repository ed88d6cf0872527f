#pragma once
// The liveness graph's memory limit (explore_graph in graph.cpp), kept
// before memory is allocated rather than after. Checking what the graph
// held every 1,024 states let it pass the limit by half (issue 27, item 5:
// 1.5 GB under a 1 GiB limit): its arrays double between two looks, and
// once the exploration is over, the graph in compressed rows is built
// beside the edge lists, and the analysis allocates its own arrays. So the
// exploration stops when what it holds, plus the next growth of an array,
// plus what the graph will need after it, would pass the limit.

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "memory_budget.hpp"

namespace morphcheck::checker::detail {

/// What a complete graph needs after the exploration, beyond the arrays it
/// holds then. With edges kept in full (eventually-assembled, the metrics),
/// the compressed-row graph is built while the edge lists still exist: a
/// target and the edge's information per edge, a row start per state. The
/// analysis then takes at most: the reverse graph of the backward search (a
/// source per edge, three arrays of a vertex per state), and the strongly
/// connected components (Boost's discovery times, roots and stack, the
/// component of each state and their member lists, up to one list per
/// state), the marks and distances kept beside them.
inline std::size_t bytes_after_exploration(std::size_t states, std::size_t edges, bool full_edges,
                                           std::size_t edge_info_bytes) {
  constexpr std::size_t kVertex = sizeof(std::uint32_t);
  const std::size_t csr = full_edges ? edges * (kVertex + edge_info_bytes) + (states + 1) * kVertex : 0;
  const std::size_t reverse = edges * kVertex + 4 * states * kVertex;
  constexpr std::size_t kComponentsPerState = 8 + 8 + 8 + 4 + 4 + 48 + 8;
  const std::size_t components = full_edges ? states * kComponentsPerState : 0;
  return csr + std::max(reverse, components) + states * 8;
}

}  // namespace morphcheck::checker::detail
