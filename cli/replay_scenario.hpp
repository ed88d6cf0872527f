#pragma once
// A parsed counterexample trace (reports/) as the Box2D replay's scenario
// (sim/): sim sits beside the checker and does not read trace files, so the
// conversion lives here, where both are in reach. Shared by `replay` and
// by `check --replay` / `sweep --replay`.
#include <string>
#include <vector>

#include "morphcheck/reports/trace.hpp"
#include "morphcheck/sim/animation.hpp"
#include "morphcheck/sim/replay.hpp"

namespace morphcheck::cli {

/// Throws InputError (commands.hpp) for a trace the replay cannot read:
/// an unknown strategy, variant, fault word or message kind, a bad sequence.
sim::ReplayScenario replay_scenario(const reports::Trace& trace);

/// The replay's result as text, and as the `morphcheck-replay` JSON object.
std::string replay_text(const sim::ReplayResult& r, const sim::ReplayScenario& sc);
std::string replay_json(const sim::ReplayResult& r, const sim::ReplayScenario& sc, std::uint64_t seed,
                        const std::string& trace_file);

/// The animation's marks: each trace step followed (its robots highlighted)
/// and each message the channel lost for the trace (sender and receiver).
std::vector<sim::AnimationMark> replay_animation_marks(const sim::ReplayResult& r, const sim::ReplayScenario& sc);

}  // namespace morphcheck::cli
