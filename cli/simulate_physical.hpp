#pragma once
// `simulate`'s physical monitors (docs/simulation.md, "Physical monitors"):
// no-double-docking and no-overlap judged on bodies and latches in every
// run, as text and as JSON (format morphcheck-physical), and their exit code.

#include <nlohmann/json.hpp>

#include <ostream>

#include "morphcheck/sim/physical_monitor.hpp"

namespace morphcheck::cli {

/// One line when nothing was seen; else every violation with its time, cycle and robots.
void print_physical(const sim::PhysicalMonitor& monitor, std::ostream& out);
nlohmann::json physical_json(const sim::PhysicalMonitor& monitor);
/// 1 when a physical monitor saw a violation, else 0.
int physical_exit_code(const sim::PhysicalMonitor& monitor);

}  // namespace morphcheck::cli
