#pragma once
// Internal to the checker: the abstract model as Z3 formulas over one
// frame of state variables (X) and the next (Y). Built from the model's own
// tables (codebooks, the core's pure step functions, the world's cells, the
// grid rule); the step generators' structure is mirrored rule by rule in
// symbolic_encoding.cpp, and tests/checker/symbolic_drift_test.cpp checks
// that the two relations have exactly the same successors.

#include <z3++.h>

#include <atomic>
#include <map>
#include <string>
#include <vector>

#include "morphcheck/checker/symbolic.hpp"
#include "morphcheck/properties/property.hpp"
#include "symbolic_seeds.hpp"

namespace morphcheck::checker {

/// Bounds every later check of `solver` to `seconds` (no bound when <= 0).
inline void set_timeout(z3::solver& solver, double seconds) {
  if (seconds <= 0) return;
  z3::params params(solver.ctx());
  params.set("timeout", static_cast<unsigned>(seconds * 1000) + 1);
  solver.set(params);
}

/// The variables of one state: each site's code, one counter per free code
/// (index code - 1), and K.
struct Frame {
  explicit Frame(z3::context& c) : k(c) {}
  std::vector<z3::expr> site;
  std::vector<z3::expr> count;
  z3::expr k;
  z3::expr_vector all() const;
};

/// One guarded command: guard over X, effect over X and Y (every variable
/// of Y is defined), and the step properties it violates (when `step_bad`,
/// over X, holds).
struct Rule {
  z3::expr guard;
  z3::expr effect;
  PropertyMask step_violations = 0;
  z3::expr step_bad;
};

class SymbolicEncoding {
 public:
  explicit SymbolicEncoding(const model::AbstractModel& m);

  const model::AbstractModel& model() const { return m_; }
  z3::context& ctx() { return ctx_; }
  const Frame& x() const { return x_; }
  const Frame& y() const { return y_; }
  Frame make_frame(const std::string& prefix);
  /// e with the variables of `from` replaced by those of `to`.
  z3::expr rename(const z3::expr& e, const Frame& from, const Frame& to) const;

  /// Over X: the initial state (K robots Flocking, every site closed), with K >= 1 left open.
  z3::expr initial() const;
  /// Over X: every counter >= 0, every site code in its codebook, K >= 1.
  z3::expr domain() const;
  /// Over X, Y: one step.
  z3::expr transition() const;
  /// Over X: the state violates property p (no-deadlock included), or false.
  z3::expr state_bad(properties::PropertyId p) const;
  /// Over X, Y: a step that violates step property p, or false.
  z3::expr step_bad(properties::PropertyId p) const;
  /// Over X: the state equals s.
  z3::expr equals(const Frame& f, const SymbolicState& s);
  SymbolicState read(const z3::model& mdl, const Frame& f) const;
  const std::vector<Rule>& rules() const { return rules_; }
  /// Over X: the run has ended (complete, or a robot locked off target); every rule's guard excludes it.
  z3::expr run_ended() const { return complete_ || off_target_; }
  /// Over X: every node of the target is docked (no newcomer joins any more).
  z3::expr finished() const { return finished_; }

 private:
  // The model's facts as formulas over X.
  z3::expr n(int code) const { return x_.count[static_cast<std::size_t>(code - 1)]; }
  z3::expr sum(const std::vector<int>& codes) const;
  template <class Pred> z3::expr site_is(int s, Pred pred) const;
  template <class Map> z3::expr site_map(int s, Map map) const;
  z3::expr present(organisms::NodeId node) const;
  z3::expr informed(organisms::NodeId node) const;
  z3::expr in_organism(organisms::NodeId node) const;
  z3::expr open(int s) const { return open_[static_cast<std::size_t>(s)]; }
  /// A code whose site does not exist (the seed alone has no site, yet its
  /// codebook has records for site 0): it never occurs, and has no tallies,
  /// rules or cells.
  bool off_map(const model::FreeRobot& f) const { return f.site >= site_count_; }

  void build_facts();
  void build_free_rules();
  void build_face_rules();
  void build_start_rules();
  void build_properties();

  /// The effect being built for one rule: new site codes, count changes.
  struct Effect {
    std::map<int, z3::expr> site;
    std::map<int, z3::expr> delta;  // code -> added to its counter
  };
  void add(const z3::expr& guard, const Effect& e, PropertyMask step_violations = 0);
  void add(const z3::expr& guard, const Effect& e, PropertyMask step_violations, const z3::expr& step_bad);
  void add_delta(Effect& e, int code, const z3::expr& d) const;
  /// One robot of `from` becomes `to` (a free record), unless `to` is empty.
  void move(Effect& e, int from, const model::FreeRobot* to) const;
  /// A robot joins the swarm from outside while the shape is unfinished.
  void newcomer_unless_finished(Effect& e) const;
  z3::expr with_face_open(int t) const;

  const model::AbstractModel& m_;
  mutable z3::context ctx_;  // formulas are built in const members too
  Frame x_, y_;
  std::vector<Rule> rules_;
  int site_count_ = 0;
  int codes_ = 0;  // free codes, 0 (empty) included

  // Facts over X.
  std::vector<z3::expr> open_, heading_, close_, aligning_, grantee_, obstructed_, latched_, pose_;
  std::vector<std::vector<std::pair<int, z3::expr>>> top_pose_;  // per site: (code, "the first body in docking pose is this code")
  std::vector<int> dead_codes_;
  z3::expr count_, finished_, complete_, off_target_, anyone_dead_;
  std::vector<z3::expr> state_bad_;  // per property
  std::vector<z3::expr> step_bad_;
};

/// An inductive invariant found by Houdini (symbolic_invariant.cpp): facts
/// about one site or one or two free codes. Holds in every reachable state
/// for every K when `inductive`; otherwise it says nothing.
struct DomainInvariant {
  enum class Kind {
    SiteNot,           // site a never has site code b
    CodeUnused,        // no robot has free code a
    AtMostOne,         // at most one robot has free code a
    CodeExcludesSite,  // while a robot has code a, site b does not have site code c
    CodesExclusive,    // no robots with codes a and b at once
  };
  struct Fact {
    Kind kind;
    int a, b, c;
    bool holds(const SymbolicState& s) const;
  };
  std::vector<Fact> facts;
  int candidates = 0;
  int site_codes = 0;
  bool inductive = false;
  int rounds = 0;   // Houdini rounds: queries that dropped candidates
  int seeds = 0;    // explicit reachable states the candidates were first checked on
  int seeded_out = 0;  // candidates those states broke (dropped without a query)
  int queries = 0;  // Z3 queries (one guarded command each)
  /// Over frame f: the domain and every fact.
  z3::expr over(SymbolicEncoding& enc, const Frame& f) const;
  bool holds(const SymbolicState& s) const;
  int count(Kind k) const;
  bool code_unused(int code) const;
};
/// Houdini over those candidates, all rounds within `seconds` (0: no
/// limit). Not inductive when Z3 gave up. Candidates false in one of
/// `seeds` (reachable states) are dropped before the first query; each
/// query is about one guarded command. `stop` (may be null), once set,
/// ends the search: not inductive.
DomainInvariant find_domain_invariant(SymbolicEncoding& enc, double seconds, const SeedStates& seeds = {},
                                      const std::atomic<bool>* stop = nullptr);

/// A lemma of the strengthening (symbolic_strengthen.cpp): "not (A and
/// B)", each atom "site s has code k" or "at least l robots have code c",
/// or its negation; or, when `allowed` is not empty, "A implies that the
/// variable of b (b.site, b.var) takes one of the values in `allowed`"
/// (for a site: its codes; for a counter: the classes 0, 1 and 2 for "two
/// or more").
struct StrengthenLemma {
  struct Atom {
    bool site = true;  // site var has code value; else count var (a free code) >= value
    int var = 0, value = 0;
    bool negated = false;
  };
  Atom a, b;
  std::vector<int> allowed;
  bool holds(const SymbolicState& s) const;
  z3::expr over(const Frame& f) const;
  std::string text() const;
  std::string key() const;  // the same for (a, b) and (b, a)
};
struct Strengthening {
  bool proved = false;
  std::vector<z3::expr> kept;  // over X: with P, inductive relative to the invariant (when proved)
  int ctis = 0, lemmas_tried = 0, lemmas_dropped = 0, queries = 0;
};
/// Tries to prove "never `bad`" (over X; `bad_step` over X, Y: a violating
/// step, or false) for every K: Houdini over lemmas made from
/// counterexamples to induction, with the property kept, relative to `dom`
/// (inductive) and to `proved` (formulas over X proved invariant with it).
/// Not proved when the time is up, Z3 gives up or no lemma blocks a
/// counterexample to induction.
Strengthening strengthen(SymbolicEncoding& enc, const DomainInvariant& dom, const std::vector<z3::expr>& proved,
                         properties::PropertyId p, const z3::expr& bad, const z3::expr& bad_step,
                         const SeedStates& seeds, double seconds);

}  // namespace morphcheck::checker
