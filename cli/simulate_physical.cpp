#include "simulate_physical.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <map>

#include "commands.hpp"

namespace morphcheck::cli {

namespace {
// The physical monitors' JSON; bump the version when a key changes meaning.
constexpr const char* kFormat = "morphcheck-physical";
constexpr int kFormatVersion = 1;
constexpr const char* kProperties[] = {"no-double-docking", "no-overlap"};
}  // namespace

void print_physical(const sim::PhysicalMonitor& m, std::ostream& out) {
  out << fmt::format("  physical monitors ({} control periods, overlap beyond {:.1f} cm): ", m.periods_checked(),
                     100.0 * m.overlap_tolerance_m());
  if (m.violations().empty()) {
    out << "no double docking, no overlap\n";
    return;
  }
  out << fmt::format("{} violation{}\n", m.violations().size(), m.violations().size() == 1 ? "" : "s");
  for (const sim::PhysicalViolation& v : m.violations()) {
    out << fmt::format("  PHYSICAL VIOLATION of {} at {:.1f} s (cycle {}, robots {}): {}\n", v.property, v.time_s,
                       v.cycle, fmt::join(v.robots, ", "), v.what);
  }
}

nlohmann::json physical_json(const sim::PhysicalMonitor& m) {
  std::map<std::string, int> counts;
  for (const char* p : kProperties) counts[p] = 0;
  nlohmann::json violations = nlohmann::json::array();
  for (const sim::PhysicalViolation& v : m.violations()) {
    ++counts[v.property];
    violations.push_back({{"time_s", v.time_s}, {"cycle", v.cycle}, {"property", v.property}, {"robots", v.robots},
                          {"what", v.what}});
  }
  return {{"format", kFormat}, {"version", kFormatVersion}, {"periods_checked", m.periods_checked()},
          {"overlap_tolerance_m", m.overlap_tolerance_m()}, {"counts", counts}, {"violations", violations}};
}

int physical_exit_code(const sim::PhysicalMonitor& m) { return m.violations().empty() ? kExitSuccess : kExitFailure; }

}  // namespace morphcheck::cli
