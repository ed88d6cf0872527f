#pragma once
// `check --engine z3` (docs/z3-engine.md): runs the symbolic
// engine on one model and says in a line what its verdicts cover.

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "morphcheck/checker/symbolic.hpp"

namespace morphcheck::cli {

struct Z3Run {
  checker::CheckResult result;
  std::shared_ptr<model::AbstractModel> trace_model;  // the explicit model at the violation's K, or null
  int trace_k = 0;
  bool all_k = false;
  int depth = 0;
  std::string note;  // for the text report: what "holds" means here, the K of the traces
  checker::SymbolicStats z3;
};

/// The text report's statistics line for this engine (what Z3 did; no state count).
std::string z3_stats_line(const Z3Run& run);

/// What `check --engine z3` was asked.
struct Z3Options {
  int depth = 0;          // --depth: bounded model checking to this depth; 0: prove for every K
  double time_limit = 0;  // --time-limit, per property
  /// --seed-states: the explicit states expanded for the all-K proof's seeds.
  std::size_t seed_states = checker::SymbolicDef{}.seed_states;
  int explicit_k = checker::SymbolicDef{}.explicit_k;  // --explicit-k
  /// --threads, --max-memory and --store, for the explicit search of what
  /// Spacer and BMC leave undecided.
  checker::CheckDef explicit_search;
};
/// Throws InputError for what the engine cannot do (liveness, an unsupported instance).
Z3Run run_z3(const model::AbstractModel& model, checker::PropertyMask properties, const Z3Options& options,
             bool liveness_requested, const std::atomic<bool>* stop);
/// What Z3 did, as the JSON report's object (its "stats" with --engine z3).
nlohmann::json z3_stats_json(const checker::SymbolicStats& z, bool all_k, double seconds);
/// The check report's JSON with the engine's fields added.
std::string with_z3_json(const std::string& doc, const Z3Run& run);

}  // namespace morphcheck::cli
