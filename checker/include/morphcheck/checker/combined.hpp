#pragma once
// The combined engine (docs/z3-engine.md, "The combined engine"): the
// explicit search at the instance's K and the Z3 engine's proof for every
// K, run side by side on the same instance. A counterexample can only come
// from the explicit search, at this K; a `holds` from either the search
// having explored everything or Z3 having proved the property for every
// K >= 1, which includes this one. Each engine drops what the other has
// decided, and the run ends once every property is decided.

#include <atomic>
#include <vector>

#include "morphcheck/checker/check_def.hpp"
#include "morphcheck/checker/result.hpp"
#include "morphcheck/checker/symbolic.hpp"
#include "morphcheck/model/abstract_model.hpp"

namespace morphcheck::checker {

struct CombinedDef {
  /// The explicit search at the instance's K: its properties are the run's,
  /// its limits and its stop (time, states, memory, interrupt) end the run.
  CheckDef search;
  /// The Z3 engine's proof for every K. Its own counterexample searches are
  /// not run (their violations would be at other K); its time limit is per
  /// property, as with --engine z3.
  SymbolicDef proof;
};

/// Where each `holds` came from, and where the engines disagreed.
struct CombinedOutcome {
  int property = 0;
  Verdict verdict = Verdict::Incomplete;
  bool proved_for_every_k = false;  // Z3 proved it (whether or not the search finished)
  bool searched_to_the_end = false; // the explicit search explored every state
  /// Z3 proved it for every K, yet the search found a counterexample at this
  /// K: one encoding is wrong. The verdict is the counterexample's.
  bool disagreement = false;
};

struct CombinedResult {
  /// The verdicts at the instance's K, the traces and the statistics of the
  /// explicit search.
  CheckResult result;
  /// Z3's run, for its statistics line (its proofs are folded into result;
  /// empty when Z3 was stopped before it could assemble its result).
  SymbolicResult proof;
  std::vector<CombinedOutcome> outcomes;  // one per outcome of result, same order
  /// Z3 was stopped because the search had explored every state and so
  /// decided every property (Z3's statistics then show how far it got, not
  /// what it could prove).
  bool proof_stopped_by_search = false;
};

/// Throws SymbolicUnsupported where the Z3 engine does not encode the instance.
CombinedResult combined_check(const model::AbstractModel& m, const CombinedDef& def);

/// The rule that folds the two engines' verdicts into one (a pure function,
/// tested on its own): a counterexample at this K wins; then a finished
/// search; then a proof for every K (a bit of proved_for_every_k); else
/// incomplete. Z3's refutations are never used: they are for some K.
std::vector<CombinedOutcome> merge_verdicts(const CheckResult& search, PropertyMask proved_for_every_k);

}  // namespace morphcheck::checker
