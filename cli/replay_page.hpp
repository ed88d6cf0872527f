#pragma once
// The page `replay --animate` writes: the replayed run with, above it, what
// the replay came to (its verdict, the step where the physics went another
// way and the world rule it points at, or when the property failed), the
// page opening on that moment, and below it the trace's message sequence
// chart (reports/trace_chart.hpp).
#include "morphcheck/reports/trace.hpp"
#include "morphcheck/sim/animation.hpp"
#include "morphcheck/sim/replay.hpp"

namespace morphcheck::cli {

sim::AnimationSummary replay_page_summary(const sim::ReplayResult& r, const sim::ReplayScenario& sc,
                                          const reports::Trace& trace);

}  // namespace morphcheck::cli
