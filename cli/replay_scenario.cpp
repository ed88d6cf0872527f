#include "replay_scenario.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <optional>
#include <regex>

#include "commands.hpp"
#include "morphcheck/model/faults.hpp"
#include "morphcheck/organisms/sequence.hpp"

namespace morphcheck::cli {

namespace {

constexpr const char* kFormat = "morphcheck-replay";
constexpr int kFormatVersion = 2;

model::Message message_of(const std::string& wire, int step) {
  for (int k = 0; k < model::kMessageKinds; ++k) {
    const auto m = static_cast<model::Message>(k);
    if (model::wire_name(m) == wire) return m;
  }
  throw InputError(fmt::format("trace step {}: unknown message kind \"{}\" (expected a name such as MSG-InRange)", step, wire));
}

// The trace's words name the site a free robot's step is about:
// "beacon of robot 0's back face detected".
std::optional<sim::ReplaySite> site_in(const std::string& words) {
  static const std::regex site(R"(robot (\S+)'s (back|left|right) face)");
  std::smatch m;
  if (!std::regex_search(words, m, site)) return std::nullopt;
  sim::ReplaySite s;
  s.recruiter = m[1].str();
  for (organisms::Side side : organisms::kAllSides) {
    if (organisms::side_name(side) == m[2].str()) s.side = side;
  }
  return s;
}

}  // namespace

sim::ReplayScenario replay_scenario(const reports::Trace& trace) {
  const reports::TraceConfig& c = trace.config;
  sim::ReplayScenario sc;
  try {
    sc.tree = organisms::parse_sequence(c.sequence);
    if (!c.node_names.empty()) sc.tree.set_names(c.node_names);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("trace configuration: shape \"{}\": {}", c.sequence, e.what()));
  }
  const auto strategy = model::parse_strategy(c.strategy);
  if (!strategy) throw InputError(fmt::format("trace configuration: unknown strategy \"{}\" (expected single or multiple)", c.strategy));
  const auto variant = model::parse_variant(c.variant);
  if (!variant) throw InputError(fmt::format("trace configuration: unknown variant \"{}\" (expected paper or hardened)", c.variant));
  const auto mutation = model::parse_mutation(c.mutation.empty() ? "none" : c.mutation);
  if (!mutation) throw InputError(fmt::format("trace configuration: unknown mutation \"{}\"", c.mutation));
  sc.protocol = {*strategy, *variant, *mutation};
  try {
    sc.faults = model::parse_faults(c.faults.empty() ? "none" : c.faults);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("trace configuration: faults: {}", e.what()));
  }
  sc.free_robots = c.free_robots;
  sc.socket = c.socket;
  sc.jostling = c.jostling;
  sc.jostle_fault = sc.faults.jostle;   // the knock-out of a robot in Docking, a named fault
  const auto give_up = model::parse_docking_give_up(c.docking_give_up);
  if (!give_up) throw InputError(fmt::format("trace configuration: unknown docking give-up \"{}\"", c.docking_give_up));
  sc.docking_give_up = *give_up;
  sc.world = c.world;
  sc.property = c.property;
  for (const reports::TraceCell& cell : trace.initial_cells) sc.initial_organism.push_back(cell.robot);
  sc.loop_start = trace.loop_start;
  for (const reports::TraceStep& t : trace.steps) {
    sim::ReplayStep s;
    s.index = t.index;
    s.robot = t.robot;
    s.text = fmt::format("{} {} -> {}: {}", t.robot, t.before, t.after, t.event);
    for (const reports::TraceMessage& m : t.messages) {
      s.messages.push_back({message_of(m.kind, t.index), m.sender, m.receiver, m.delivered});
    }
    for (const reports::TraceInput& in : t.inputs) s.inputs.push_back({in.robot, in.event, in.face, in.after});
    s.becomes = t.becomes;
    s.site = site_in(t.event);
    s.give_up = t.event.rfind(model::kGiveUpEvent, 0) == 0;
    sc.steps.push_back(std::move(s));
  }
  if (trace.version < 2) throw InputError("trace version 1 has no core inputs per step; the replay needs version 2");
  return sc;
}

std::string replay_verdict(const sim::ReplayResult& r) {
  if (r.outcome == sim::ReplayOutcome::reproduced && !r.settings.empty()) return "reproduced with named settings";
  return sim::to_string(r.outcome);
}

nlohmann::ordered_json replay_configuration(const reports::TraceConfig& c, const sim::ReplayOptions& o,
                                            const sim::ReplayResult& r) {
  nlohmann::ordered_json j;
  j["instance"] = {{"shape", c.shape},         {"sequence", c.sequence}, {"strategy", c.strategy},
                   {"variant", c.variant},     {"mutation", c.mutation.empty() ? "none" : c.mutation},
                   {"free_robots", c.free_robots}, {"faults", c.faults.empty() ? "none" : c.faults},
                   {"socket", c.socket},       {"jostling", c.jostling}, {"world", c.world},
                   {"docking_give_up", c.docking_give_up}, {"property", c.property}};
  j["seed"] = o.seed;
  j["replay"] = {{"placements", o.placements},
                 {"named_settings", o.named_settings},
                 {"max_hold_s", r.max_hold_s},
                 {"deadlock_window_s", r.deadlock_window_s},
                 {"step_timeout_s", o.step_timeout_s},
                 {"settle_s", o.settle_s},
                 {"time_limit_s", o.time_limit_s},
                 {"loop_rounds", o.loop_rounds}};
  return j;
}

std::string replay_text(const sim::ReplayResult& r, const sim::ReplayScenario& sc) {
  std::string out = fmt::format("replay of {} ({} steps{}): {}\n", r.property, sc.steps.size(),
                                sc.loop_start ? fmt::format(", a lasso from step {}", *sc.loop_start) : "",
                                replay_verdict(r));
  if (!r.verification.empty()) out += fmt::format("  trace {}\n", r.verification);
  switch (r.outcome) {
    case sim::ReplayOutcome::reproduced:
      out += fmt::format("  {} failed at {:.1f} s: {}\n", r.property, r.failed_at_s.value_or(0.0), r.monitor);
      break;
    case sim::ReplayOutcome::not_reproduced:
      out += fmt::format("  diverged at {}\n", r.expected);
      out += fmt::format("  physics: {}\n", r.physics);
      out += fmt::format("  world rule: {}\n", r.world_rule);
      break;
    case sim::ReplayOutcome::error:
      out += fmt::format("  error: {}\n", r.error);
      break;
  }
  for (const std::string& s : r.settings) out += fmt::format("  setting: {}\n", s);
  for (const std::string& s : r.extra_steps) out += fmt::format("  not in the trace: {}\n", s);
  for (const sim::ReplayLoss& l : r.losses) {
    out += fmt::format("  lost as the trace says (step {}): {} {} -> {}{}\n", l.step, model::wire_name(l.kind), l.sender,
                       l.receiver.empty() ? "every receiver" : l.receiver,
                       l.struck ? fmt::format(" at {:.1f} s", l.time_s) : " (never sent after the step)");
  }
  out += fmt::format("  {} (run {} of those tried); deliveries held at most {:.1f} s (the IR latency); deadlock "
                     "window {:.1f} s\n",
                     sim::describe(r.placement), r.attempts, r.max_hold_s, r.deadlock_window_s);
  out += fmt::format("  {} of {} steps followed, {:.1f} s simulated, trajectory hash {:016x}\n", r.steps_followed,
                     sc.steps.size(), r.simulated_s, r.trajectory_hash);
  return out;
}

std::string replay_json(const sim::ReplayResult& r, const reports::Trace& trace, const sim::ReplayScenario& sc,
                        const sim::ReplayOptions& o, const std::string& trace_file) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["version"] = kFormatVersion;
  j["trace"] = trace_file;
  j["verification"] = r.verification;
  j["configuration"] = replay_configuration(trace.config, o, r);
  j["seed"] = o.seed;
  j["property"] = r.property;
  j["world"] = sc.world;
  j["outcome"] = sim::to_string(r.outcome);
  j["verdict"] = replay_verdict(r);
  j["settings"] = r.settings;
  j["placement"] = {{"index", r.placement.index}, {"words", sim::describe(r.placement)}};
  j["attempts"] = r.attempts;
  j["extra_steps"] = r.extra_steps;
  j["failed_at_s"] = r.failed_at_s ? nlohmann::ordered_json(*r.failed_at_s) : nlohmann::ordered_json(nullptr);
  j["monitor"] = r.monitor;
  j["diverged_step"] = r.diverged_step >= 0 ? nlohmann::ordered_json(r.diverged_step) : nlohmann::ordered_json(nullptr);
  j["expected"] = r.expected;
  j["physics"] = r.physics;
  j["world_rule"] = r.world_rule;
  j["error"] = r.error;
  j["steps"] = sc.steps.size();
  j["steps_followed"] = r.steps_followed;
  j["loop_start"] = sc.loop_start ? nlohmann::ordered_json(*sc.loop_start) : nlohmann::ordered_json(nullptr);
  j["rounds"] = r.rounds;
  j["simulated_s"] = r.simulated_s;
  j["trajectory_hash"] = fmt::format("{:016x}", r.trajectory_hash);
  auto& marks = j["marks"] = nlohmann::ordered_json::array();
  for (const sim::ReplayMark& m : r.marks) marks.push_back({{"step", m.step}, {"t", m.time_s}, {"round", m.round}});
  auto& losses = j["losses"] = nlohmann::ordered_json::array();
  for (const sim::ReplayLoss& l : r.losses) {
    losses.push_back({{"step", l.step}, {"kind", std::string(model::wire_name(l.kind))}, {"sender", l.sender},
                      {"receiver", l.receiver}, {"struck", l.struck},
                      {"t", l.struck ? nlohmann::ordered_json(l.time_s) : nlohmann::ordered_json(nullptr)}});
  }
  auto& robots = j["robots"] = nlohmann::ordered_json::object();
  for (const auto& [name, body] : r.robots) robots[name] = body;
  return j.dump(2) + "\n";
}

std::vector<sim::AnimationMark> replay_animation_marks(const sim::ReplayResult& r, const sim::ReplayScenario& sc) {
  auto body = [&](const std::string& name) -> std::optional<sim::BodyId> {
    for (const auto& [n, b] : r.robots) {
      if (n == name) return b;
    }
    return std::nullopt;
  };
  std::vector<sim::AnimationMark> marks;
  for (const sim::ReplayMark& m : r.marks) {
    const sim::ReplayStep& st = sc.steps.at(static_cast<std::size_t>(m.step));
    sim::AnimationMark a;
    a.time_s = m.time_s;
    a.label = fmt::format("step {}{}: {}", m.step, m.round > 0 ? fmt::format(" (cycle, round {})", m.round) : "", st.text);
    std::vector<std::string> names{st.robot};
    for (const sim::ReplayInput& in : st.inputs) names.push_back(in.robot);
    for (const std::string& n : names) {
      const auto b = body(n);
      if (b && std::find(a.bodies.begin(), a.bodies.end(), *b) == a.bodies.end()) a.bodies.push_back(*b);
    }
    marks.push_back(std::move(a));
  }
  for (const sim::ReplayLoss& l : r.losses) {
    if (!l.struck) continue;
    sim::AnimationMark a;
    a.time_s = l.time_s;
    a.loss = true;
    a.label = fmt::format("lost (step {}): {} {} -> {}", l.step, model::wire_name(l.kind), l.sender,
                          l.receiver.empty() ? "every receiver" : l.receiver);
    for (const std::string& n : {l.sender, l.receiver}) {
      if (const auto b = body(n)) a.bodies.push_back(*b);
    }
    marks.push_back(std::move(a));
  }
  std::stable_sort(marks.begin(), marks.end(),
                   [](const sim::AnimationMark& x, const sim::AnimationMark& y) { return x.time_s < y.time_s; });
  return marks;
}

}  // namespace morphcheck::cli
