#include "trail_walk.hpp"

#include <fmt/format.h>

#include <charconv>
#include <regex>
#include <sstream>

namespace morphcheck::promela::detail {

namespace {

struct Collect final : model::SuccessorSink {
  int words = 1;
  std::vector<std::pair<std::vector<std::uint64_t>, model::Label>> out;
  void operator()(const std::uint64_t* w, model::Label label) override { out.emplace_back(std::vector<std::uint64_t>(w, w + words), label); }
};

}  // namespace

ImportedTrail walk_trail(const checker::ProtocolSystem& system, const std::string& spin_output,
                         properties::PropertyMask properties, const PickStep& pick) {
  const model::AbstractModel& m = system.model();
  const properties::Evaluator& eval = system.evaluator();
  const properties::PropertyMask safety = properties & ~properties::bit(properties::PropertyId::NoDeadlock);

  ImportedTrail result;
  std::vector<std::uint64_t> state(static_cast<std::size_t>(m.words()));
  m.initial_state(state.data());
  result.path.states.push_back(state);
  model::Decoded d;
  Collect collect;
  collect.words = m.words();
  std::vector<TrailCandidate> successors;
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
    // Digits of any length: one that does not fit is no step of any map.
    const std::string digits = match[1].str();
    std::size_t id = 0;
    if (const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), id); ec != std::errc{}) {
      throw ExportError(fmt::format("line {}: step MC {} is not in the map (no step has so large a number)", line_no,
                                    digits.size() > 40 ? digits.substr(0, 40) + "..." : digits));
    }
    m.decode(state.data(), d);
    const std::uint64_t open = m.open_sites(d);
    collect.out.clear();
    m.successors(d, open, collect);
    successors.clear();
    for (auto& [words, label] : collect.out) {
      TrailCandidate c;
      c.state = std::move(words);
      m.decode(c.state.data(), c.decoded);
      c.label = label;
      c.step_bits = eval.step_violations(d, open, label) & safety;
      c.state_bits = eval.state_violations(c.decoded, m.open_sites(c.decoded), safety) & safety;
      successors.push_back(std::move(c));
    }
    const TrailCandidate& taken = successors.at(pick(line_no, id, state, d, successors));
    result.path.labels.push_back(taken.label.pack());
    result.path.states.push_back(taken.state);
    state = taken.state;
    last_bits = taken.step_bits | taken.state_bits;
    last_step_bits = taken.step_bits;
  }
  if (last_bits != 0) {
    result.property = properties::in_mask(last_bits).front();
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

}  // namespace morphcheck::promela::detail
