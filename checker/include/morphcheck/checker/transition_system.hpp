#pragma once
// What an engine explores: fixed-size states of a few 64-bit words, an
// initial state and a successor function, with properties as bit masks. The
// engines know nothing else of any model.

#include <cstdint>
#include <memory>
#include <string>

namespace morphcheck::checker {

using PropertyMask = std::uint32_t;

/// Receives the successors of one state.
class SuccessorVisitor {
 public:
  virtual ~SuccessorVisitor() = default;
  /// `step_violations`: properties this very step violates.
  virtual void operator()(const std::uint64_t* successor, std::uint64_t label, PropertyMask step_violations) = 0;
};

struct Expansion {
  PropertyMask state_violations = 0;  // properties the expanded state violates
  bool final = false;                 // the run may end here: no deadlock if nothing follows
                                      // (only meaningful when there are no successors)
  bool reduced = false;               // expand_reduced: only an ample set of the successors was reported
};

/// The states the search has stored so far (partial-order reduction's cycle
/// proviso): while level d is expanded, exactly the states of levels 0..d.
class VisitedSet {
 public:
  virtual ~VisitedSet() = default;
  virtual bool contains(const std::uint64_t* state) const = 0;
};

/// Per-thread working memory of a system (caches, decoded buffers).
class Expander {
 public:
  virtual ~Expander() = default;
  /// Reports the successors of `state` and the properties in `undecided`
  /// that it violates; properties outside `undecided` need not be checked.
  virtual Expansion expand(const std::uint64_t* state, SuccessorVisitor& visit,
                           PropertyMask undecided = ~PropertyMask{0}) = 0;
  /// Partial-order reduction (docs/checker.md): may report only an ample
  /// set of the successors, none of which is in `visited` (the proviso:
  /// every reduced edge leads to a new state). The default reports them all.
  virtual Expansion expand_reduced(const std::uint64_t* state, SuccessorVisitor& visit, PropertyMask undecided,
                                   const VisitedSet& /*visited*/) {
    return expand(state, visit, undecided);
  }
};

class TransitionSystem {
 public:
  virtual ~TransitionSystem() = default;
  /// Words per state; the top bit of the last word is always 0.
  virtual int words() const = 0;
  /// How many low bits of word `word` of a state can be set (the visited
  /// set stores no more); 63 unless the system knows better.
  virtual int word_bits(int /*word*/) const { return 63; }
  virtual void initial_state(std::uint64_t* out) const = 0;
  virtual std::unique_ptr<Expander> make_expander() const = 0;
  /// The properties this system can decide.
  virtual PropertyMask properties() const = 0;
  /// The property bit that stands for "no deadlock", or 0 if none.
  virtual PropertyMask deadlock_property() const = 0;
  /// Why expand_reduced never reduces for this system (empty: it may).
  virtual std::string reduction_unsupported() const { return "the system offers no partial-order reduction"; }

  // Liveness hooks (checker/liveness.hpp). The defaults are safe: no goal
  // (so a liveness property can only be violated, never wrongly hold), one
  // fairness class for every step (fairness then excludes no cycle), and no
  // docking rounds.
  /// The state is the goal of the liveness properties (the finished shape).
  virtual bool is_goal(const std::uint64_t* /*state*/) const { return false; }
  /// The fairness class of a step: weak and strong fairness are imposed per
  /// class (e.g. one class per robot and kind of step). kUnconstrained: no
  /// fairness constraint covers the step (an environment fault): it is never
  /// owed, and taking it serves no class.
  virtual std::uint32_t fairness_class(std::uint64_t /*label*/) const { return 0; }
  static constexpr std::uint32_t kUnconstrained = 0xffffffffu;
  /// 1 when the step from `source` to `target` closes a parallel docking
  /// round, else 0 (docs/checker.md, "Liveness"). A step with weight 1 must
  /// never lie on a cycle.
  virtual std::uint32_t round_weight(const std::uint64_t* /*source*/, std::uint64_t /*label*/,
                                     const std::uint64_t* /*target*/) const {
    return 0;
  }
};

}  // namespace morphcheck::checker
