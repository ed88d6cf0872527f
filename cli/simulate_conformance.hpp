#pragma once
// `simulate --conformance`: the conformance monitor's report (docs/simulation.md,
// "Conformance") as text and as JSON (format morphcheck-conformance), and its exit code.

#include <nlohmann/json.hpp>

#include <ostream>

#include "morphcheck/sim/conformance.hpp"

namespace morphcheck::cli {

/// Per rule taken, the count; then every missing step with its time, robots and the states before and after.
void print_conformance(const sim::ConformanceReport& report, std::ostream& out);
nlohmann::json conformance_json(const sim::ConformanceReport& report);
/// 1 when physics took a step the model lacks, 3 when part of the run could
/// not be checked (and nothing is missing), else 0.
int conformance_exit_code(const sim::ConformanceReport& report);

}  // namespace morphcheck::cli
