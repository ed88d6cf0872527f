#pragma once
// One case of a sweep: the geometric pre-analysis, then (unless it condemns
// the shape) the same check `morphcheck check` runs, safety then liveness,
// single-threaded, with the counterexample written to the traces folder.

#include <optional>
#include <string>

#include "liveness_options.hpp"
#include "replay_option.hpp"
#include "morphcheck/checker/check_def.hpp"
#include "morphcheck/checker/sweep.hpp"
#include "morphcheck/model/docking_give_up.hpp"
#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::cli {

struct SweepCaseDef {
  checker::CheckDef def;          // limits, safety mask (threads forced to 1)
  LivenessSelection liveness;
  std::string traces_dir;         // empty: no trace files
  ReplayTally* replays = nullptr; // --replay: each counterexample replayed in Box2D
  bool explore_all = false;       // --explore-all: no early decisions (docs/checker.md, "Sweeps")
  bool symmetry = true;           // search self-mirror shapes up to the mirror image; --no-symmetry: every state
  std::string docking_give_up = std::string(model::to_string(model::kDefaultDockingGiveUp));  // as for check
};

/// Fills status, verdicts, property, reason, trace_file, states, seconds of
/// `c` (whose shape and configuration are set).
void run_sweep_case(const organisms::Tree& tree, const SweepCaseDef& def, checker::SweepCase& c);

/// Why the geometry alone rules the shape out for this strategy, or nullopt.
std::optional<std::string> condemned_by_geometry(const organisms::Tree& tree, const std::string& strategy);

}  // namespace morphcheck::cli
