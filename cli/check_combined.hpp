#pragma once
// `check --engine combined` (docs/z3-engine.md, "The combined engine"): the
// explicit search at K beside Z3's proof for every K, and what the report
// says about which engine decided what.

#include <atomic>
#include <string>

#include "check_z3.hpp"
#include "morphcheck/checker/combined.hpp"

namespace morphcheck::cli {

struct CombinedRun {
  checker::CombinedResult combined;
  Z3Run proof;       // the Z3 half, for its statistics line and JSON
  std::string note;  // for the text report: who decided each holds, any disagreement
};

/// `search` is the explicit search's definition (properties, limits, stop);
/// `z3` the proof's options. Throws InputError for what the Z3 engine cannot
/// encode, or for liveness.
CombinedRun run_combined(const model::AbstractModel& model, const checker::CheckDef& search, const Z3Options& z3,
                         bool liveness_requested);

/// The check report's JSON with the engine's fields added: each verdict's
/// "decided_by", and the "engine" and "z3" objects.
std::string with_combined_json(const std::string& doc, const CombinedRun& run);

}  // namespace morphcheck::cli
