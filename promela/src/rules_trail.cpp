// Reads a SPIN counterexample of the rules export back into the model:
// the rules are rebuilt from the instance (the map's fingerprint of the
// Promela loop must match, so the map and the rules are the same), each
// `MC <id>` of `spin -t` is applied to the counter view of the current
// state, and the model's own successor function must offer a successor
// with exactly that view. The property at the end is the explicit
// evaluator's, as for a trace `check` writes.

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "morphcheck/checker/symbolic.hpp"
#include "morphcheck/checker/symbolic_rules.hpp"
#include "morphcheck/promela/export.hpp"
#include "rules_emit.hpp"
#include "rules_trail.hpp"
#include "trail_walk.hpp"

namespace morphcheck::promela::detail {

ImportedTrail import_rules_trail(const checker::ProtocolSystem& system, const nlohmann::json& map, const std::string& spin_output,
                                 properties::PropertyMask properties) {
  const model::AbstractModel& m = system.model();
  const properties::PropertyMask safety = properties & ~properties::bit(properties::PropertyId::NoDeadlock);
  if (!(map.contains("version") && map.at("version") == kRulesMapFormatVersion)) {
    throw ExportError(fmt::format("not a morphcheck-promela-rules-map version {} file", kRulesMapFormatVersion));
  }
  checker::SymbolicRules r;
  try {
    r = checker::symbolic_rules(m);
  } catch (const checker::SymbolicUnsupported& e) {
    throw ExportError(fmt::format("the map's instance has no rules: {}", e.what()));
  }
  if (map.value("digest", "") != digest(rules_loop(r, safety).text)) {
    throw ExportError("the map was written for other rules than this morphcheck builds for its instance (another version?)");
  }

  return walk_trail(system, spin_output, properties,
                    [&](int line_no, std::size_t id, const std::vector<std::uint64_t>& state, const model::Decoded&,
                        const std::vector<TrailCandidate>& successors) {
    if (id >= r.commands.size()) {
      throw ExportError(fmt::format("line {}: step MC {} is not in the map ({} commands)", line_no, id, r.commands.size()));
    }
    const checker::RuleCommand& c = r.commands[id];
    const std::vector<int> values = checker::rule_values(checker::symbolic_state(m, state.data()));
    if (checker::evaluate(r, c.guard, values) == 0) {
      throw ExportError(fmt::format("line {}: step MC {} does not apply here: its guard is false in this state", line_no, id));
    }
    const checker::SymbolicState want = checker::rule_state(r, checker::apply(r, c, values));
    for (std::size_t k = 0; k < successors.size(); ++k) {
      if (checker::symbolic_state(m, successors[k].state.data()) == want) return k;
    }
    throw ExportError(fmt::format("line {}: the model has no successor that step MC {} leads to", line_no, id));
  });
}

}  // namespace morphcheck::promela::detail
