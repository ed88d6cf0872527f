// Reads a SPIN counterexample of the rules export back into the model:
// the rules are rebuilt from the instance (the map's fingerprint of the
// Promela loop must match, so the map and the rules are the same), each
// `MC <id>` of `spin -t` is applied to the counter view of the current
// state, and the model's own successor function must offer a successor
// with exactly that view. The property at the end is the explicit
// evaluator's, as for a trace `check` writes.

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <regex>
#include <sstream>

#include "morphcheck/checker/symbolic.hpp"
#include "morphcheck/checker/symbolic_rules.hpp"
#include "morphcheck/promela/export.hpp"
#include "rules_emit.hpp"
#include "rules_trail.hpp"

namespace morphcheck::promela::detail {

namespace {

struct Collect final : model::SuccessorSink {
  int words = 1;
  std::vector<std::pair<std::vector<std::uint64_t>, model::Label>> out;
  void operator()(const std::uint64_t* w, model::Label label) override { out.emplace_back(std::vector<std::uint64_t>(w, w + words), label); }
};

}  // namespace

ImportedTrail import_rules_trail(const checker::ProtocolSystem& system, const nlohmann::json& map, const std::string& spin_output,
                                 properties::PropertyMask properties) {
  const model::AbstractModel& m = system.model();
  const properties::Evaluator& eval = system.evaluator();
  const properties::PropertyMask safety = properties & ~properties::bit(properties::PropertyId::NoDeadlock);
  if (map.value("version", 0) != kRulesMapFormatVersion) {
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

  ImportedTrail result;
  std::vector<std::uint64_t> state(static_cast<std::size_t>(m.words()));
  m.initial_state(state.data());
  result.path.states.push_back(state);
  model::Decoded d;
  model::Decoded next;
  Collect collect;
  collect.words = m.words();
  properties::PropertyMask last_bits = 0;
  properties::PropertyMask last_step_bits = 0;

  static const std::regex kStep(R"(\bMC (\d+)\b)");
  std::istringstream lines(spin_output);
  std::string line;
  int line_no = 0;
  while (std::getline(lines, line)) {
    ++line_no;
    std::smatch match;
    if (!std::regex_search(line, match, kStep)) continue;
    const std::size_t id = std::stoul(match[1].str());
    if (id >= r.commands.size()) {
      throw ExportError(fmt::format("line {}: step MC {} is not in the map ({} commands)", line_no, id, r.commands.size()));
    }
    const checker::RuleCommand& c = r.commands[id];
    const std::vector<int> values = checker::rule_values(checker::symbolic_state(m, state.data()));
    if (checker::evaluate(r, c.guard, values) == 0) {
      throw ExportError(fmt::format("line {}: step MC {} does not apply here: its guard is false in this state", line_no, id));
    }
    const checker::SymbolicState want = checker::rule_state(r, checker::apply(r, c, values));
    m.decode(state.data(), d);
    const std::uint64_t open = m.open_sites(d);
    collect.out.clear();
    m.successors(d, open, collect);
    bool found = false;
    for (const auto& [words, label] : collect.out) {
      if (checker::symbolic_state(m, words.data()) != want) continue;
      m.decode(words.data(), next);
      const properties::PropertyMask step_bits = eval.step_violations(d, open, label) & safety;
      const properties::PropertyMask state_bits = eval.state_violations(next, m.open_sites(next), safety) & safety;
      result.path.labels.push_back(label.pack());
      result.path.states.push_back(words);
      state = words;
      last_bits = step_bits | state_bits;
      last_step_bits = step_bits;
      found = true;
      break;
    }
    if (!found) throw ExportError(fmt::format("line {}: the model has no successor that step MC {} leads to", line_no, id));
  }
  if (last_bits != 0) {
    result.property = properties::in_mask(last_bits).front();
    result.path.ends_with_violating_step = (last_step_bits & properties::bit(result.property)) != 0;
    return result;
  }
  m.decode(state.data(), d);
  collect.out.clear();
  m.successors(d, m.open_sites(d), collect);
  if (!collect.out.empty() || m.complete(d) || m.off_target(d)) {
    throw ExportError("the trail ends in a state that violates none of the exported properties");
  }
  result.property = properties::PropertyId::NoDeadlock;
  return result;
}

}  // namespace morphcheck::promela::detail
