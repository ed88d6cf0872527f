#pragma once
// The Z3 engine's transition system (docs/z3-engine.md,
// "Encoding") at one concrete K, as plain data for other tools: the
// Promela export (docs/promela.md, "From the rules") turns it into SPIN
// guarded commands. A state is one value per variable: each candidate
// site's code, then one counter per free-robot code (the counter view of
// the explicit model's sorted multiset of free-robot codes, SymbolicState).
// Each command is one of the encoding's rules with K replaced by its value
// and Z3's simplifier applied: a guard over the state, the new value of
// every variable it changes (each a term over the state before the step),
// the step properties it may violate, and whether the successor ends the
// run. No Z3 type appears here; the terms are a small expression DAG.

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "morphcheck/checker/symbolic.hpp"
#include "morphcheck/properties/property.hpp"

namespace morphcheck::checker {

/// One node of a term. Variables are numbered sites first (0 .. sites - 1),
/// then counters (sites + code - 1). Booleans are 0 and 1.
struct RuleTerm {
  enum class Op : std::uint8_t { Int, Var, Not, And, Or, Ite, Add, Sub, Mul, Neg, Eq, Ne, Lt, Le, Gt, Ge };
  Op op = Op::Int;
  std::int64_t value = 0;            // Int: the constant; Var: the variable's number
  std::vector<std::uint32_t> args;   // indices into SymbolicRules::terms
};

struct RuleCommand {
  std::uint32_t rule = 0;   // the encoding's rule (its index among all rules)
  std::uint32_t guard = 0;  // over the state before the step
  /// Variables the step changes and their new values, each over the state
  /// before the step (a parallel assignment). Variables left out keep theirs.
  std::vector<std::pair<int, std::uint32_t>> assign;
  properties::PropertyMask step_violations = 0;  // step properties violated when `step_bad` holds (before the step)
  std::uint32_t step_bad = 0;
  /// Over the state before the step: the successor ends the run (complete,
  /// or a robot locked off target). may_end / may_continue say whether Z3
  /// finds a state in the variables' domains where the guard holds and it
  /// does / does not (both: the emitter tests `ends`).
  std::uint32_t ends = 0;
  bool may_end = true;
  bool may_continue = true;
};

struct SymbolicRules {
  int sites = 0;
  int counters = 0;     // free codes 1 .. counters
  int k = 0;            // the instance's K (robots roaming at once)
  int site_codes = 0;   // a site's code is in 0 .. site_codes - 1
  int max_count = 0;    // a counter is in 0 .. max_count (the explicit model's free slots)
  int rules_total = 0;  // the encoding's rules, including those whose guard is false at this K
  std::vector<RuleTerm> terms;
  std::vector<RuleCommand> commands;
  std::vector<int> initial;    // per variable: the explicit model's initial state
  /// Per variable: no command changes it, so it keeps its initial value;
  /// the terms have it replaced by that constant.
  std::vector<bool> constant;
  /// Per state property, over the state (no-deadlock: a constant false
  /// term; it is the absence of an enabled command).
  std::array<std::uint32_t, properties::kPropertyCount> state_bad{};
  std::uint32_t run_ended = 0;  // complete or off target: the model's end of a run

  int variables() const { return sites + counters; }
};

/// The rules of `m` at its K. Throws SymbolicUnsupported for the instances
/// the encoding refuses (docs/checker.md) and for a capped model.
SymbolicRules symbolic_rules(const model::AbstractModel& m);

/// The value of term t in a state given per variable.
std::int64_t evaluate(const SymbolicRules& r, std::uint32_t t, const std::vector<int>& values);
/// The variables' values of a state, and back.
std::vector<int> rule_values(const SymbolicState& s);
SymbolicState rule_state(const SymbolicRules& r, const std::vector<int>& values);
/// The state after command c (the caller checked its guard).
std::vector<int> apply(const SymbolicRules& r, const RuleCommand& c, const std::vector<int>& values);

}  // namespace morphcheck::checker
