#include "check_z3.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "commands.hpp"

namespace morphcheck::cli {

Z3Run run_z3(const model::AbstractModel& model, checker::PropertyMask properties, int depth, double time_limit,
             bool liveness_requested, const std::atomic<bool>* stop) {
  if (liveness_requested) {
    throw InputError("--engine z3 decides the safety properties only; always-assemblable and eventually-assembled "
                     "need the explicit engine");
  }
  checker::SymbolicDef def;
  def.properties = properties;
  def.depth = depth;
  def.time_limit_seconds = time_limit;
  def.stop = stop;
  checker::SymbolicResult r;
  try {
    r = checker::symbolic_check(model, def);
  } catch (const checker::SymbolicUnsupported& e) {
    throw InputError(e.what());
  }
  Z3Run run{std::move(r.result), r.trace_model, r.trace_k, r.all_k, depth, {}};
  if (run.all_k) {
    run.note = "  engine z3: 'holds' is proved for every K >= 1 (Spacer)";
  } else {
    run.note = fmt::format("  engine z3: bounded model checking at K = {} to depth {}", model.instance().free_robots, depth);
  }
  if (run.trace_model) run.note += fmt::format("; counterexamples at K = {}", run.trace_k);
  run.note += "\n";
  return run;
}

std::string with_z3_json(const std::string& doc, const Z3Run& run) {
  nlohmann::json j = nlohmann::json::parse(doc);
  j["engine"] = {{"name", "z3"},
                 {"all_k", run.all_k},
                 {"bmc_depth", run.all_k ? nlohmann::json(nullptr) : nlohmann::json(run.depth)},
                 {"trace_k", run.trace_model ? nlohmann::json(run.trace_k) : nlohmann::json(nullptr)}};
  return j.dump(2) + "\n";
}

}  // namespace morphcheck::cli
