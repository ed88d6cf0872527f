#pragma once
// A hand-made TransitionSystem for the liveness tests: states are small
// numbers, edges are listed by hand, and a label carries its fairness class
// (label / 100; class kFaultClass stands for a fault, a step no fairness
// constraint covers) and its docking-round weight (label % 100 == 99), so
// every answer can be worked out on paper.

#include <cstdint>
#include <memory>
#include <set>
#include <vector>

#include "morphcheck/checker/result.hpp"
#include "morphcheck/checker/transition_system.hpp"

namespace morphcheck::testing {

/// label / 100 == kFaultClass: a fault step (TransitionSystem::kUnconstrained).
inline constexpr std::uint64_t kFaultClass = 9;

struct ToyEdge {
  std::uint64_t from;
  std::uint64_t to;
  std::uint64_t label;
};

class ToySystem final : public checker::TransitionSystem {
 public:
  ToySystem(std::vector<ToyEdge> edges, std::set<std::uint64_t> goals) : edges_(std::move(edges)), goals_(std::move(goals)) {}

  int words() const override { return 1; }
  void initial_state(std::uint64_t* out) const override { out[0] = 0; }
  std::unique_ptr<checker::Expander> make_expander() const override { return std::make_unique<Expander>(*this); }
  checker::PropertyMask properties() const override { return 0; }
  checker::PropertyMask deadlock_property() const override { return 0; }
  bool is_goal(const std::uint64_t* s) const override { return goals_.count(s[0]) != 0; }
  std::uint32_t fairness_class(std::uint64_t label) const override {
    return label / 100 == kFaultClass ? kUnconstrained : static_cast<std::uint32_t>(label / 100);
  }
  std::uint32_t round_weight(const std::uint64_t*, std::uint64_t label, const std::uint64_t*) const override {
    return label % 100 == 99 ? 1 : 0;
  }

  /// The system has the step from -label-> to.
  bool has_step(std::uint64_t from, std::uint64_t label, std::uint64_t to) const {
    for (const ToyEdge& e : edges_) if (e.from == from && e.to == to && e.label == label) return true;
    return false;
  }

 private:
  class Expander final : public checker::Expander {
   public:
    explicit Expander(const ToySystem& s) : s_(s) {}
    checker::Expansion expand(const std::uint64_t* state, checker::SuccessorVisitor& visit, checker::PropertyMask) override {
      for (const ToyEdge& e : s_.edges_) {
        if (e.from == state[0]) visit(&e.to, e.label, 0);
      }
      return {};
    }
   private:
    const ToySystem& s_;
  };
  std::vector<ToyEdge> edges_;
  std::set<std::uint64_t> goals_;
};

}  // namespace morphcheck::testing
