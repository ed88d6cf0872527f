#include "simulate_conformance.hpp"

#include <fmt/format.h>

#include "commands.hpp"

namespace morphcheck::cli {

namespace {
// The conformance report's JSON; bump the version when a key changes meaning.
constexpr const char* kFormat = "morphcheck-conformance";
constexpr int kFormatVersion = 1;
}  // namespace

void print_conformance(const sim::ConformanceReport& r, std::ostream& out) {
  out << fmt::format("conformance: {} of {} changes of the abstract state explained by the model, {} missing step{}; "
                     "{} assembly phase{} checked, {} to the model's complete state\n",
                     r.explained, r.changes, r.missing.size(), r.missing.size() == 1 ? "" : "s", r.cycles_checked,
                     r.cycles_checked == 1 ? "" : "s", r.cycles_complete);
  out << "  rules physics took (count):\n";
  for (const auto& [rule, count] : r.taken) out << fmt::format("    {:<48} {}\n", rule, count);
  std::string never;
  for (const std::string& rule : r.offered) {
    if (!r.taken.contains(rule)) never += (never.empty() ? "" : ", ") + rule;
  }
  if (!never.empty()) out << "  offered by the model, never taken: " << never << '\n';
  for (const sim::MissingStep& m : r.missing) {
    std::string robots;
    for (sim::BodyId b : m.robots) robots += (robots.empty() ? "" : ", ") + std::to_string(b);
    out << fmt::format("  MISSING STEP at {:.1f} s (cycle {}, robots {}): a \"holds\" may be unsound\n", m.time_s, m.cycle,
                       robots.empty() ? "none" : robots);
    out << "    change: " << m.changes << '\n';
    out << "    before: " << m.before << '\n';
    out << "    after:  " << m.after << '\n';
  }
  for (const std::string& why : r.incomplete) out << "  not fully checked: " << why << '\n';
}

nlohmann::json conformance_json(const sim::ConformanceReport& r) {
  nlohmann::json taken = nlohmann::json::object();
  for (const auto& [rule, count] : r.taken) taken[rule] = count;
  nlohmann::json missing = nlohmann::json::array();
  for (const sim::MissingStep& m : r.missing) {
    missing.push_back({{"time_s", m.time_s}, {"cycle", m.cycle}, {"robots", m.robots}, {"change", m.changes},
                       {"before", m.before}, {"after", m.after}});
  }
  return {{"format", kFormat}, {"version", kFormatVersion}, {"changes", r.changes}, {"explained", r.explained},
          {"cycles_checked", r.cycles_checked}, {"cycles_complete", r.cycles_complete}, {"taken", taken},
          {"offered", r.offered}, {"missing", missing}, {"incomplete", r.incomplete}};
}

int conformance_exit_code(const sim::ConformanceReport& r) {
  if (!r.missing.empty()) return kExitFailure;
  if (!r.incomplete.empty()) return kExitIncomplete;
  return kExitSuccess;
}

}  // namespace morphcheck::cli
