#pragma once
// Test helpers: a state's successors as (state, label) pairs, every
// reachable state, and the check that a counterexample's every step is one
// of the model's transitions.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <set>
#include <utility>
#include <vector>

#include "morphcheck/checker/result.hpp"
#include "morphcheck/checker/transition_system.hpp"
#include "morphcheck/model/model_limitation.hpp"

namespace morphcheck::checker::test {

using Step = std::pair<std::vector<std::uint64_t>, std::uint64_t>;  // successor state, packed label

inline std::vector<Step> successors_of(const TransitionSystem& sys, Expander& ex, const std::vector<std::uint64_t>& state) {
  struct Collect final : SuccessorVisitor {
    int words;
    std::vector<Step> out;
    explicit Collect(int w) : words(w) {}
    void operator()(const std::uint64_t* s, std::uint64_t label, PropertyMask) override {
      out.emplace_back(std::vector<std::uint64_t>(s, s + words), label);
    }
  } c(sys.words());
  ex.expand(state.data(), c, 0);
  return std::move(c.out);
}

/// Every state reachable from the initial one, breadth first, each passed
/// to visit once (small instances only). A state whose successors the model
/// refuses to build (model::ModelLimitation: a mutant can lead there) is
/// visited but not expanded; returns how many such states there were.
template <class Visit>
std::size_t for_each_reachable(const TransitionSystem& sys, Visit&& visit) {
  auto ex = sys.make_expander();
  std::vector<std::uint64_t> init(static_cast<std::size_t>(sys.words()));
  sys.initial_state(init.data());
  std::set<std::vector<std::uint64_t>> seen{init};
  std::deque<std::vector<std::uint64_t>> queue{init};
  std::size_t refused = 0;
  while (!queue.empty()) {
    const std::vector<std::uint64_t> state = std::move(queue.front());
    queue.pop_front();
    visit(state);
    std::vector<Step> steps;
    try {
      steps = successors_of(sys, *ex, state);
    } catch (const model::ModelLimitation&) {
      ++refused;
    }
    for (auto& [next, label] : steps) {
      if (seen.insert(next).second) queue.push_back(std::move(next));
    }
  }
  return refused;
}

/// Each step of cx is a transition the model generates from the state before it.
inline void expect_transitions(const TransitionSystem& sys, const Counterexample& cx) {
  auto ex = sys.make_expander();
  for (std::size_t i = 0; i < cx.labels.size(); ++i) {
    const auto steps = successors_of(sys, *ex, cx.states[i]);
    EXPECT_NE(std::find(steps.begin(), steps.end(), Step(cx.states[i + 1], cx.labels[i])), steps.end())
        << "step " << i << " is not a transition";
  }
}

}  // namespace morphcheck::checker::test
