#pragma once
// How fast the explored graph reaches its goal: docking rounds (fewest and
// most over the runs that finish) and the expected number of steps under a
// uniformly random scheduler (an absorbing Markov chain).

#include <cstdint>
#include <vector>

#include "graph.hpp"
#include "morphcheck/checker/liveness.hpp"

namespace morphcheck::checker::detail {

/// Vertices from which a goal vertex is reachable (goal vertices included),
/// with their distance in steps to the nearest one (kNoVertex otherwise).
std::vector<VertexId> distance_to_goal(const ExploredGraph& g);

CompletionMetrics completion_metrics(const ExploredGraph& g, const std::vector<VertexId>& distance);

}  // namespace morphcheck::checker::detail
