// Reads a SPIN counterexample back into the model: `spin -t` replays the
// trail and prints `MC <id>` for each d_step it takes; each id names a
// tabulated step (footprint and effect, in the map), and the model's own
// successor function must offer exactly that step in the current state.

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <regex>
#include <sstream>

#include "footprint.hpp"
#include "morphcheck/promela/export.hpp"
#include "rules_trail.hpp"

namespace morphcheck::promela {

namespace {

struct Collect final : model::SuccessorSink {
  int words = 1;
  std::vector<std::pair<std::vector<std::uint64_t>, model::Label>> out;
  void operator()(const std::uint64_t* w, model::Label label) override { out.emplace_back(std::vector<std::uint64_t>(w, w + words), label); }
};

}  // namespace

ImportedTrail import_trail(const checker::ProtocolSystem& system, const std::string& map_json, const std::string& spin_output,
                           properties::PropertyMask properties) {
  using detail::Values;
  const model::AbstractModel& m = system.model();
  const properties::Evaluator& eval = system.evaluator();
  const properties::PropertyMask safety = properties & ~properties::bit(properties::PropertyId::NoDeadlock);
  nlohmann::json map;
  try {
    map = nlohmann::json::parse(map_json);
  } catch (const nlohmann::json::exception& e) {
    throw ExportError(fmt::format("the map is not JSON: {}", e.what()));
  }
  if (map.value("format", "") == "morphcheck-promela-rules-map") return detail::import_rules_trail(system, map, spin_output, properties);
  if (map.value("format", "") != "morphcheck-promela-map" || map.value("version", 0) != kMapFormatVersion) {
    throw ExportError(fmt::format("not a morphcheck-promela-map version {} file", kMapFormatVersion));
  }
  const nlohmann::json& entries = map.at("entries");
  const detail::Footprint fp(m);

  ImportedTrail result;
  std::vector<std::uint64_t> state(static_cast<std::size_t>(m.words()));
  m.initial_state(state.data());
  result.path.states.push_back(state);
  model::Decoded d;
  model::Decoded next;
  Collect collect;
  collect.words = m.words();
  std::int64_t last_bits = 0;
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
    if (id >= entries.size()) throw ExportError(fmt::format("line {}: step MC {} is not in the map ({} entries)", line_no, id, entries.size()));
    const nlohmann::json& entry = entries[id];
    const int s = entry.at("site").get<int>();
    const Values key = entry.at("key").get<Values>();
    const Values effect = entry.at("effect").get<Values>();
    m.decode(state.data(), d);
    if (fp.key(d, s) != key) {
      throw ExportError(fmt::format("line {}: step MC {} does not apply here: the state's footprint at site {} is not its own",
                                    line_no, id, s));
    }
    const std::uint64_t open = m.open_sites(d);
    collect.out.clear();
    m.successors(d, open, collect);
    bool found = false;
    for (const auto& [words, label] : collect.out) {
      if (label.site != s) continue;
      m.decode(words.data(), next);
      const properties::PropertyMask step_bits = eval.step_violations(d, open, label) & safety;
      const properties::PropertyMask state_bits = eval.state_violations(next, m.open_sites(next), safety) & safety;
      if (fp.effect(d, next, s, step_bits, state_bits) != effect) continue;
      result.path.labels.push_back(label.pack());
      result.path.states.push_back(words);
      state = words;
      last_bits = static_cast<std::int64_t>(step_bits | state_bits);
      last_step_bits = step_bits;
      found = true;
      break;
    }
    if (!found) throw ExportError(fmt::format("line {}: the model has no step MC {} in this state", line_no, id));
  }
  if (last_bits != 0) {
    const auto bits = static_cast<properties::PropertyMask>(last_bits);
    result.property = properties::in_mask(bits).front();
    // A step property (the step itself violates it), or the state it reached.
    result.path.ends_with_violating_step = (last_step_bits & properties::bit(result.property)) != 0;
    return result;
  }
  // No assertion at the end: SPIN's invalid end state, a state without steps that is not the run's end.
  m.decode(state.data(), d);
  collect.out.clear();
  m.successors(d, m.open_sites(d), collect);
  if (!collect.out.empty() || m.complete(d) || m.off_target(d)) {
    throw ExportError("the trail ends in a state that violates none of the exported properties");
  }
  result.property = properties::PropertyId::NoDeadlock;
  return result;
}

}  // namespace morphcheck::promela
