#pragma once
// eventually-assembled on the explored graph: the fair strongly connected
// components that avoid the goal, and a lasso into one of them.

#include <optional>
#include <string>

#include "graph.hpp"
#include "morphcheck/checker/liveness.hpp"

namespace morphcheck::checker::detail {

struct FairRunResult {
  bool violated = false;
  std::optional<Counterexample> trace;  // a lasso, or a finite run that stops short of the goal
  std::string reason;
};

FairRunResult find_unfinished_fair_run(const ExploredGraph& g, Fairness fairness, bool want_trace);

/// Vertices reachable from the initial state through non-goal vertices
/// only, goal vertices excluded: where a run that never finishes can be.
std::vector<std::uint8_t> before_goal(const ExploredGraph& g);

}  // namespace morphcheck::checker::detail
