#pragma once
// The explored graph the liveness engine works on: every reachable state
// once, numbered in breadth-first order from the initial state (so id 0 is
// initial and lower ids are never farther from it), and every transition as
// an edge of a Boost.Graph compressed sparse row graph carrying its label,
// its fairness class and its docking-round weight.

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/range/iterator_range.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "morphcheck/checker/check_def.hpp"
#include "morphcheck/checker/result.hpp"
#include "morphcheck/checker/transition_system.hpp"

namespace morphcheck::checker::detail {

struct EdgeInfo {
  std::uint64_t label = 0;
  std::uint32_t fairness = 0;   // TransitionSystem::fairness_class(label)
  std::uint8_t round = 0;       // TransitionSystem::round_weight
};

// 32-bit vertex and edge indices: half the bytes of the default, and a sweep
// never comes near four billion states.
using CsrGraph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, EdgeInfo,
                                                    boost::no_property, std::uint32_t, std::uint32_t>;
using VertexId = std::uint32_t;
inline constexpr VertexId kNoVertex = ~VertexId{0};

struct ExploredGraph {
  int words = 1;
  std::vector<std::uint64_t> states;       // id * words .. : the state's words
  std::vector<VertexId> parent;            // breadth-first tree: kNoVertex for the initial state
  std::vector<std::uint64_t> parent_label; // the label of the tree edge into the state
  std::vector<std::uint8_t> goal;          // TransitionSystem::is_goal
  CsrGraph graph;
  bool complete = false;                   // every reachable state was expanded
  std::string incomplete_reason;
  double seconds = 0;

  std::size_t size() const { return goal.size(); }
  const std::uint64_t* state(VertexId v) const { return &states[static_cast<std::size_t>(v) * static_cast<std::size_t>(words)]; }
  std::size_t bytes() const;
};

/// Breadth-first exploration of everything reachable, single-threaded,
/// within def's state, memory and time limits (a limit leaves complete false
/// and an empty graph).
ExploredGraph explore_graph(const TransitionSystem& system, const CheckDef& def);

/// A counterexample along `path` (vertex ids, consecutive ones joined by the
/// labels in `labels`).
Counterexample make_counterexample(const ExploredGraph& g, const std::vector<VertexId>& path,
                                   const std::vector<std::uint64_t>& labels);
/// The breadth-first tree path from the initial state to v.
void tree_path(const ExploredGraph& g, VertexId v, std::vector<VertexId>& path, std::vector<std::uint64_t>& labels);

}  // namespace morphcheck::checker::detail
