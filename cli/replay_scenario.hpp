#pragma once
// A parsed counterexample trace (reports/) as the Box2D replay's scenario
// (sim/): sim sits beside the checker and does not read trace files, so the
// conversion lives here, where both are in reach. Shared by `replay` and
// by `check --replay` / `sweep --replay`.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphcheck/reports/trace.hpp"
#include "morphcheck/sim/animation.hpp"
#include "morphcheck/sim/replay.hpp"

namespace morphcheck::cli {

/// Throws InputError (commands.hpp) for a trace the replay cannot read:
/// an unknown strategy, variant, fault word or message kind, a bad sequence.
sim::ReplayScenario replay_scenario(const reports::Trace& trace);

/// "reproduced", "reproduced with named settings" (a setting `simulate`
/// does not have, or an injected fault, ReplayResult::settings), "not
/// reproduced" or "error".
std::string replay_verdict(const sim::ReplayResult& r);

/// The configuration a replay ran with: the trace's instance and property,
/// the seed and the replay's own settings (JSON, for `replay --json` and
/// the outcomes of `check --replay` / `sweep --replay`).
nlohmann::ordered_json replay_configuration(const reports::TraceConfig& c, const sim::ReplayOptions& o,
                                            const sim::ReplayResult& r);

/// The replay's result as text, and as the `morphcheck-replay` JSON object.
std::string replay_text(const sim::ReplayResult& r, const sim::ReplayScenario& sc);
std::string replay_json(const sim::ReplayResult& r, const reports::Trace& trace, const sim::ReplayScenario& sc,
                        const sim::ReplayOptions& o, const std::string& trace_file);

/// The animation's marks: each trace step followed (its robots highlighted)
/// and each message the channel lost for the trace (sender and receiver).
std::vector<sim::AnimationMark> replay_animation_marks(const sim::ReplayResult& r, const sim::ReplayScenario& sc);

}  // namespace morphcheck::cli
