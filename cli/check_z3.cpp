#include "check_z3.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "commands.hpp"

namespace morphcheck::cli {

Z3Run run_z3(const model::AbstractModel& model, checker::PropertyMask properties, const Z3Options& options,
             bool liveness_requested, const std::atomic<bool>* stop) {
  const int depth = options.depth;
  if (liveness_requested) {
    throw InputError("--engine z3 decides the safety properties only; always-assemblable and eventually-assembled "
                     "need the explicit engine");
  }
  checker::SymbolicDef def;
  def.properties = properties;
  def.depth = depth;
  def.time_limit_seconds = options.time_limit;
  def.seed_states = options.seed_states;
  def.explicit_k = options.explicit_k;
  def.explicit_search = options.explicit_search;
  def.stop = stop;
  checker::SymbolicResult r;
  try {
    r = checker::symbolic_check(model, def);
  } catch (const checker::SymbolicUnsupported& e) {
    throw InputError(e.what());
  }
  Z3Run run{std::move(r.result), r.trace_model, r.trace_k, r.all_k, depth, {}, r.z3};
  if (run.all_k) {
    run.note = "  engine z3: 'holds' is proved for every K >= 1 (an inductive invariant: Houdini's, or Spacer's)";
  } else {
    run.note = fmt::format("  engine z3: bounded model checking at K = {} to depth {}", model.instance().free_robots, depth);
  }
  if (run.trace_model) run.note += fmt::format("; counterexamples at K = {}", run.trace_k);
  run.note += "\n";
  return run;
}

std::string z3_stats_line(const Z3Run& run) {
  const checker::SymbolicStats& z = run.z3;
  std::string line = fmt::format("  z3: {} variables per state, {} guarded commands", z.variables, z.commands);
  if (run.all_k && z.invariant_inductive) {
    line += fmt::format("; invariant: {} of {} candidate facts kept in {} Houdini rounds, {:.2f} s ({} site codes and {} free "
                        "codes never occur), {} propert{} proved by it alone",
                        z.invariant_facts, z.invariant_candidates, z.invariant_rounds, z.invariant_seconds,
                        z.excluded_site_codes, z.excluded_free_codes, z.proved_by_invariant,
                        z.proved_by_invariant == 1 ? "y" : "ies");
    if (z.invariant_seeds > 0) {
      line += fmt::format(" ({} candidates first dropped on {} explicit states at K = 1..{}, {:.2f} s; {} Z3 queries)",
                          z.invariant_seeded_out, z.invariant_seeds, z.seed_k, z.seed_seconds, z.invariant_queries);
    }
    line += fmt::format(", {} by induction relative to it", z.proved_by_induction);
    if (z.strengthen_queries > 0) {
      line += fmt::format(", {} by strengthening ({} counterexamples to induction blocked, {} lemmas kept of {} tried, "
                          "{} Z3 queries, {:.2f} s)",
                          z.proved_by_strengthening, z.strengthen_ctis, z.strengthen_lemmas_kept, z.strengthen_lemmas_tried,
                          z.strengthen_queries, z.strengthen_seconds);
    }
  } else if (run.all_k) {
    line += fmt::format("; no invariant (Houdini stopped in round {} of {} candidates, {:.2f} s)", z.invariant_rounds,
                        z.invariant_candidates, z.invariant_seconds);
  }
  if (run.all_k) {
    line += fmt::format("; Spacer: {} proved, {} refuted, {} undecided, deepest level {}, {:.2f} s", z.spacer_proved,
                        z.spacer_refuted, z.spacer_unknown, z.spacer_max_level, z.spacer_seconds);
  }
  if (z.bmc_k_max > 0) {
    const std::string ks = z.bmc_k_min == z.bmc_k_max ? fmt::format("K = {}", z.bmc_k_min)
                                                      : fmt::format("K = {}..{}", z.bmc_k_min, z.bmc_k_max);
    line += fmt::format("; BMC at {} unrolled to depth {}, {:.2f} s", ks, z.bmc_depth, z.bmc_seconds);
    if (z.bmc_found > 0) {
      line += fmt::format(" ({} violation{} Spacer had not refuted)", z.bmc_found, z.bmc_found == 1 ? "" : "s");
    }
  }
  if (z.explicit_k_max > 0) {
    const std::string ks = z.explicit_k_max == 1 ? "K = 1" : fmt::format("K = 1..{}", z.explicit_k_max);
    line += fmt::format("; explicit engine at {} ({} searched to the end): {} violation{} found, "
                        "{} states, {:.2f} s",
                        ks, z.explicit_k_done == 0 ? "none" : fmt::format("K <= {}", z.explicit_k_done), z.explicit_found,
                        z.explicit_found == 1 ? "" : "s", z.explicit_states, z.explicit_seconds);
  }
  return line + fmt::format("; {:.2f} s in all\n", run.result.stats.seconds);
}

nlohmann::json z3_stats_json(const checker::SymbolicStats& z, bool all_k, double seconds) {
  const bool bmc_run = z.bmc_k_max > 0;
  return {{"seconds", seconds},
                {"variables", z.variables},
                {"commands", z.commands},
                {"invariant", all_k ? nlohmann::json{{"inductive", z.invariant_inductive},
                                                         {"rounds", z.invariant_rounds},
                                                         {"seconds", z.invariant_seconds},
                                                         {"candidates", z.invariant_candidates},
                                                         {"facts", z.invariant_facts},
                                                         {"excluded_site_codes", z.excluded_site_codes},
                                                         {"excluded_free_codes", z.excluded_free_codes},
                                                         {"proved", z.proved_by_invariant},
                                                         {"seeds", z.invariant_seeds},
                                                         {"seeded_out", z.invariant_seeded_out},
                                                         {"seed_seconds", z.seed_seconds},
                                                         {"queries", z.invariant_queries},
                                                         {"proved_by_induction", z.proved_by_induction},
                                                         {"proved_by_strengthening", z.proved_by_strengthening},
                                                         {"strengthening", {{"ctis", z.strengthen_ctis},
                                                                            {"lemmas_tried", z.strengthen_lemmas_tried},
                                                                            {"lemmas_kept", z.strengthen_lemmas_kept},
                                                                            {"queries", z.strengthen_queries},
                                                                            {"seconds", z.strengthen_seconds}}}}
                                        : nlohmann::json(nullptr)},
                {"spacer", all_k ? nlohmann::json{{"proved", z.spacer_proved},
                                                      {"refuted", z.spacer_refuted},
                                                      {"undecided", z.spacer_unknown},
                                                      {"max_level", z.spacer_max_level},
                                                      {"seconds", z.spacer_seconds}}
                                     : nlohmann::json(nullptr)},
                {"bmc", bmc_run ? nlohmann::json{{"depth", z.bmc_depth},
                                                 {"k_min", z.bmc_k_min},
                                                 {"k_max", z.bmc_k_max},
                                                 {"found_without_spacer", z.bmc_found},
                                                 {"seconds", z.bmc_seconds}}
                                : nlohmann::json(nullptr)},
                {"explicit", z.explicit_k_max > 0 ? nlohmann::json{{"k_max", z.explicit_k_max},
                                                                   {"k_done", z.explicit_k_done},
                                                                   {"found", z.explicit_found},
                                                                   {"states", z.explicit_states},
                                                                   {"seconds", z.explicit_seconds}}
                                                  : nlohmann::json(nullptr)}};
}

std::string with_z3_json(const std::string& doc, const Z3Run& run) {
  nlohmann::json j = nlohmann::json::parse(doc);
  // Z3 stores no states: the explicit search's counters would be zeros, so
  // the engine's own figures replace them (docs/z3-engine.md).
  j["stats"] = z3_stats_json(run.z3, run.all_k, run.result.stats.seconds);
  j["engine"] = {{"name", "z3"},
                 {"all_k", run.all_k},
                 {"bmc_depth", run.all_k ? nlohmann::json(nullptr) : nlohmann::json(run.depth)},
                 {"trace_k", run.trace_model ? nlohmann::json(run.trace_k) : nlohmann::json(nullptr)}};
  return j.dump(2) + "\n";
}

}  // namespace morphcheck::cli
