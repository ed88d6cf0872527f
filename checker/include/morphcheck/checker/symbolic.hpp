#pragma once
// The Z3 engine (docs/z3-engine.md): the abstract model as a
// transition system over integer counters, one per free-robot code, with K
// a parameter; bounded model checking at a concrete K, and proofs for every
// K >= 1 with Z3's Horn-clause engine (Spacer). Violations are replayed on
// the explicit model, so their traces are the explicit engine's.

#include <array>
#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "morphcheck/checker/check_def.hpp"
#include "morphcheck/checker/result.hpp"
#include "morphcheck/model/abstract_model.hpp"

namespace morphcheck::checker {

/// An instance the Z3 engine does not encode (the message says which part).
class SymbolicUnsupported : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A state as the symbolic encoding sees it: each site's code and, per free
/// code 1 .. free_codes() - 1, how many free robots have it.
struct SymbolicState {
  std::vector<int> site;
  std::vector<int> count;  // count[c - 1]: robots with free code c
  friend bool operator==(const SymbolicState&, const SymbolicState&) = default;
  friend auto operator<=>(const SymbolicState&, const SymbolicState&) = default;
};
SymbolicState symbolic_state(const model::AbstractModel& m, const std::uint64_t* words);

class SymbolicEncoding;
struct DomainInvariant;

/// Houdini's invariant as a test sees it: the kept facts (kind, a, b, c;
/// symbolic_encoding.hpp, DomainInvariant), and what it took.
struct InvariantSummary {
  bool inductive = false;
  std::vector<std::array<int, 4>> facts;
  int seeds = 0, seeded_out = 0, queries = 0, rounds = 0;
};

/// The symbolic relation of one model, for tests (the drift guard): the
/// successors Z3 finds for a state, by enumerating the relation's models.
class SymbolicModel {
 public:
  explicit SymbolicModel(const model::AbstractModel& m);  // throws SymbolicUnsupported
  ~SymbolicModel();
  std::vector<SymbolicState> successors(const SymbolicState& s) const;
  /// Bit p set when s violates state property p (no-deadlock included).
  PropertyMask state_violations(const SymbolicState& s) const;
  int rules() const;
  /// The invariant the all-K proofs assume (symbolic_invariant.cpp; found
  /// on first use, no time limit): must hold in every reachable state, for
  /// every K.
  bool in_domain_invariant(const SymbolicState& s) const;
  /// How many facts it kept; -1 when it was not found inductive.
  int invariant_facts() const;
  /// Houdini again, its candidates first checked on the explicit model's
  /// reachable states at K = 1 .. seed_k (none when 0), at most max_states.
  InvariantSummary invariant_with_seeds(int seed_k, std::size_t max_states) const;

 private:
  const DomainInvariant& invariant() const;
  std::unique_ptr<SymbolicEncoding> enc_;
  mutable std::shared_ptr<DomainInvariant> invariant_;
};

struct SymbolicDef {
  PropertyMask properties = ~PropertyMask{0};
  /// 0: prove every property for all K >= 1 (Spacer); a violation is then
  /// searched for by BMC at K = 1 .. kMaxFreeRobots up to `search_depth`,
  /// and reported at its shortest length and, among the K that reach that
  /// length, the smallest K.
  /// D > 0: BMC to depth D at the instance's K only.
  int depth = 0;
  int search_depth = 60;
  /// Houdini's seeds (symbolic_seeds.cpp): the explicit model's reachable
  /// states at K = 1 .. seed_k, at most seed_states expanded (0: no seeds).
  /// A speed-up only: the invariant is checked inductive by Z3 either way.
  int seed_k = 3;
  std::size_t seed_states = 3000000;
  double time_limit_seconds = 0;  // per property; 0: none
  /// Before Spacer, strengthening from counterexamples to induction
  /// (symbolic_strengthen.cpp), within strengthen_seconds per property
  /// (0: the time limit).
  bool strengthen = true;
  double strengthen_seconds = 0;
  /// Spacer's time per property (0: the time limit). What Spacer leaves
  /// undecided is then searched by BMC within the time limit.
  double spacer_seconds = 0;
  /// Before Spacer, BMC to this many steps (K = 1 .. kMaxFreeRobots) over
  /// the properties still open, within the time limit (0: none).
  int quick_bmc_depth = 12;
  /// The explicit engine at K = 1 .. explicit_k, in that order (0: not),
  /// searches for violations twice: after the BMC before Spacer, at most
  /// quick_explicit_states states at each K, over what is still open; and
  /// last over what Spacer and BMC left undecided, within the time limit in
  /// all. A violation found is reported at the first K that has one, at its
  /// shortest length there; a K searched without one decides nothing for
  /// every K, so the property stays incomplete.
  int explicit_k = 3;
  /// false: none of the counterexample searches above (the BMC before and
  /// after Spacer, the explicit ones) is run, and a property Spacer refutes
  /// is violated for some K without a trace: the combined engine, whose
  /// counterexamples come from its own search at one K.
  bool counterexamples = true;
  std::uint64_t quick_explicit_states = 1000000;
  /// That search's threads, memory limit, visited set and state limit (at
  /// each K); its properties, time limit and stop are the engine's.
  CheckDef explicit_search;
  /// Set (e.g. by a signal handler) to stop Z3 like a limit: incomplete. May be null.
  const std::atomic<bool>* stop = nullptr;
  /// Another engine running beside this one (combined.hpp): the properties
  /// it has decided, skipped here (the Spacer query of one in progress is
  /// interrupted; they end incomplete here), and where each property proved
  /// for every K is published the moment it is. Either may be null.
  const std::atomic<PropertyMask>* decided_elsewhere = nullptr;
  std::atomic<PropertyMask>* proved_out = nullptr;
};

/// What Z3 did, for the report's statistics line: Z3 stores no states, so
/// there is no state count; instead the relation's size, Spacer's queries
/// and the deepest level it reached, and the depth BMC unrolled to.
struct SymbolicStats {
  int variables = 0;  // per state: one per site, one counter per free code, K
  int commands = 0;   // guarded commands of the transition relation
  int spacer_proved = 0, spacer_refuted = 0, spacer_unknown = 0;
  int spacer_max_level = 0;  // the deepest frame (level) Spacer opened, over its queries
  // The invariant given to Spacer (symbolic_invariant.cpp): found inductive
  // (else nothing is assumed), in how many Houdini rounds, how many of the
  // candidate facts it kept, of which "site s never has code k" and "no
  // robot has code c"; and how many properties it proved alone.
  bool invariant_inductive = false;
  int invariant_rounds = 0;
  int invariant_candidates = 0, invariant_facts = 0;
  int excluded_site_codes = 0, excluded_free_codes = 0;
  int proved_by_invariant = 0;
  // Seeds: distinct explicit states (as the encoding sees them) and the
  // candidates they broke; Z3 queries (one guarded command each).
  int invariant_seeds = 0, invariant_seeded_out = 0, invariant_queries = 0;
  int seed_k = 0;  // the seeds' K = 1 .. seed_k
  double seed_seconds = 0;
  // Properties proved by induction relative to the invariant (no Spacer).
  int proved_by_induction = 0;
  // Properties proved by strengthening (symbolic_strengthen.cpp: lemmas
  // from counterexamples to induction), over every property tried: the
  // counterexamples to induction blocked, the lemmas tried and those kept
  // in the proofs, and the time it took.
  int proved_by_strengthening = 0;
  int strengthen_ctis = 0, strengthen_lemmas_tried = 0, strengthen_lemmas_kept = 0, strengthen_queries = 0;
  double strengthen_seconds = 0;
  double invariant_seconds = 0;
  double spacer_seconds = 0;
  int bmc_depth = 0;           // steps BMC unrolled (0: BMC not run)
  int bmc_k_min = 0, bmc_k_max = 0;  // the K it searched
  /// Violations BMC found that Spacer had not refuted (before Spacer ran,
  /// or after it stopped undecided).
  int bmc_found = 0;
  double bmc_seconds = 0;
  // The explicit search of what Spacer and BMC left undecided: the largest
  // K it ran at (0: not run) and the largest it searched to the end, its
  // states and time, and the violations it found.
  int explicit_k_max = 0;
  int explicit_k_done = 0;
  int explicit_found = 0;
  std::uint64_t explicit_states = 0;
  double explicit_seconds = 0;
};

struct SymbolicResult {
  CheckResult result;
  SymbolicStats z3;
  /// The explicit model the traces are states of (the instance at the K of
  /// the violation); null when nothing was violated.
  std::shared_ptr<model::AbstractModel> trace_model;
  int trace_k = 0;
  bool all_k = false;  // the Holds verdicts are for every K >= 1
};

SymbolicResult symbolic_check(const model::AbstractModel& m, const SymbolicDef& def);

}  // namespace morphcheck::checker
