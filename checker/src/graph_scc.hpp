#pragma once
// Strongly connected components of a part of the explored graph, through
// boost::strong_components on a filtered view.

#include <cstdint>
#include <vector>

#include "graph.hpp"

namespace morphcheck::checker::detail {

/// Components of the subgraph induced by the vertices with keep[v] != 0,
/// leaving out the edges whose source has cut[v] != 0 (cut may be empty).
/// Returns the members of each component; components are in Tarjan's order,
/// which is a reverse topological order (a component comes after every
/// component it reaches). comp[v] is v's component, or kNoVertex if not kept.
std::vector<std::vector<VertexId>> components(const ExploredGraph& g, const std::vector<std::uint8_t>& keep,
                                              const std::vector<std::uint8_t>& cut, std::vector<VertexId>& comp);

/// The component has an edge inside it (a single vertex with a self-loop counts).
bool has_internal_edge(const ExploredGraph& g, const std::vector<VertexId>& members, const std::vector<VertexId>& comp,
                       const std::vector<std::uint8_t>& cut);

}  // namespace morphcheck::checker::detail
