#pragma once
// Symmetry reduction (docs/checker.md, "Mirror symmetry reduction"): a
// search over the quotient of a system by an automorphism g of order 2, a
// map on states with succ(g(s)) = g(succ(s)), g(initial) = initial and
// every property invariant under it. The search stores and expands only the
// canonical member min(s, g(s)) of each orbit (by the words, word 0 first);
// a counterexample of the quotient is turned back into a run of the system
// by replaying it from the initial state.

#include <cstdint>
#include <memory>
#include <string>

#include "morphcheck/checker/result.hpp"
#include "morphcheck/checker/transition_system.hpp"

namespace morphcheck::model {
class AbstractModel;
}

namespace morphcheck::checker {

class StateSymmetry {
 public:
  virtual ~StateSymmetry() = default;
  /// Writes g(state) into `out` (as many words as the system's states).
  virtual void apply(const std::uint64_t* state, std::uint64_t* out) const = 0;
};

/// The canonical member of state's orbit, min(state, g(state)) compared
/// word by word from word 0, into `out`; true when it is g(state) != state.
bool canonicalise(const StateSymmetry& g, int words, const std::uint64_t* state, std::uint64_t* out);

/// The quotient of `system` by g, as a system of its own: its states are
/// the canonical ones, each successor is canonicalised, every property and
/// label is the system's (a label is that of the step from the canonical
/// state that the canonical successor stands for). breadth_first_search
/// with CheckDef::symmetry set explores it and lifts its counterexamples.
std::unique_ptr<TransitionSystem> quotient_system(const TransitionSystem& system, const StateSymmetry& g);

/// A counterexample of the quotient (its states canonical) as a run of
/// `system` of the same length: from the initial state, each step the first
/// concrete step into the next orbit; the last one, when the trace ends with
/// a violating step, also violates `property` as a step. Used by the sweep's
/// single-pass search (check_safety_and_liveness with LivenessDef::symmetry).
Counterexample lift_counterexample(const TransitionSystem& system, const StateSymmetry& g, const Counterexample& quotient,
                                   PropertyMask property);

/// The protocol model's mirror automorphism (model/mirror_map.hpp) as a
/// StateSymmetry; null with `why_not` set when the instance has none.
std::unique_ptr<StateSymmetry> mirror_symmetry(const model::AbstractModel& model, std::string& why_not);

}  // namespace morphcheck::checker
