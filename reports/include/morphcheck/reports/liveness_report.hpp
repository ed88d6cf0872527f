#pragma once
// The liveness part of a check report: verdicts of always-assemblable and
// eventually-assembled, the completion metrics (docking rounds, expected
// steps), the stored graph's size; as text lines and as a "liveness" member
// of the morphcheck-check JSON object. Lassos become traces with loop_start.

#include <string>

#include "morphcheck/checker/liveness.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/reports/trace.hpp"

namespace morphcheck::reports {

std::string liveness_to_text(const checker::LivenessResult& result);
/// `check_json` is a document from check_to_json; returns it with a
/// "liveness" member added (see docs/checker.md, "Liveness").
std::string with_liveness_json(const std::string& check_json, const checker::LivenessResult& result);
/// The same member on its own, as a JSON text (for the sweep report).
std::string liveness_json_member(const checker::LivenessResult& result);
/// 0 all hold, 1 a violation, 3 incomplete.
int exit_code_for(const checker::LivenessResult& result);
/// A trace for a liveness counterexample: the steps as build_trace gives
/// them, the liveness property's name, the reason and, for a lasso, loop_start.
Trace build_liveness_trace(const checker::ProtocolSystem& system, const checker::LivenessOutcome& outcome,
                           const std::string& shape_name);

}  // namespace morphcheck::reports
