#pragma once
// Test helpers: a state's successors as (state, label) pairs, and the check
// that a counterexample's every step is one of them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "morphcheck/checker/result.hpp"
#include "morphcheck/checker/transition_system.hpp"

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
