#pragma once
// Internal to the checker: a visitor that keeps every successor of a state
// and its label, for the engines that walk a state's successors after the
// search (counterexample replay, the liveness graph).

#include <cstdint>
#include <vector>

#include "morphcheck/checker/transition_system.hpp"

namespace morphcheck::checker::detail {

struct CollectSuccessors final : SuccessorVisitor {
  int words;
  std::vector<std::uint64_t> states;  // successors, `words` each
  std::vector<std::uint64_t> labels;
  explicit CollectSuccessors(int w) : words(w) {}
  void operator()(const std::uint64_t* s, std::uint64_t label, PropertyMask) override {
    states.insert(states.end(), s, s + words);
    labels.push_back(label);
  }
  void clear() { states.clear(); labels.clear(); }
};

}  // namespace morphcheck::checker::detail
