// The trace verifier (trace_verify.hpp). It generates no step of its own:
// the model's successor relation (AbstractModel::successors, with input
// recording on, as the trace builder uses it) gives the candidates, the
// trace builder's step writer writes each as the checker would, and the
// checker's ProtocolSystem decides the property at the end, so a trace is
// judged by the same code that found it.

#include "morphcheck/reports/trace_verify.hpp"

#include "morphcheck/checker/liveness.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <unordered_set>
#include <vector>

#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/model/describe.hpp"
#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/organisms/shape_library.hpp"
#include "morphcheck/organisms/text_escape.hpp"
#include "morphcheck/properties/property.hpp"
#include "trace_step_writer.hpp"

namespace morphcheck::reports {

namespace {

using Words = std::vector<std::uint64_t>;

constexpr std::string_view kAlwaysAssemblable = "always-assemblable";
constexpr std::string_view kEventuallyAssembled = "eventually-assembled";

/// Text from the file or the model, quoted for a message (escaped: the file
/// may hold control bytes).
std::string quoted(std::string_view text) {
  std::string s = organisms::escape_text(text);
  if (s.size() > 120) s = s.substr(0, 117) + "...";
  return "\"" + s + "\"";
}

class Failer {
 public:
  explicit Failer(const std::string& where) : where_(organisms::escape_text(where)) {}
  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw TraceMismatchError(fmt::format("{}: error: {}: {}", where_, path.empty() ? "/" : path, message));
  }

 private:
  std::string where_;
};

// ---------------------------------------------------------------------------
// The instance the trace names.

std::optional<properties::PropertyId> safety_property(std::string_view name) {
  for (const properties::PropertyInfo& p : properties::all_properties()) if (p.name == name) return p.id;
  return std::nullopt;
}

/// The trace's sequence and robot names are those of `named`: `shape`
/// names it in "SHAPE is SEQUENCE", `of` in "robot I of OF".
void check_names(const TraceConfig& c, const organisms::Tree& named, const std::string& shape, const std::string& of,
                 const Failer& f) {
  if (named.sequence() != c.sequence) {
    f.fail("/configuration/sequence", fmt::format("{} is {}, the trace has {}", shape, quoted(named.sequence()), quoted(c.sequence)));
  }
  for (std::size_t i = 0; i < named.size() && i < c.node_names.size(); ++i) {
    const std::string expected = named.display_name(static_cast<organisms::NodeId>(i));
    if (expected != c.node_names[i]) {
      f.fail(fmt::format("/configuration/node_names/{}", i),
             fmt::format("robot {} of {} is named {}, the trace has {}", i, of, quoted(expected), quoted(c.node_names[i])));
    }
  }
}

organisms::Tree target_of(const TraceConfig& c, const Failer& f) {
  organisms::Tree tree;
  try {
    tree = organisms::parse_sequence(c.sequence, organisms::kMaxRobots);
  } catch (const organisms::ParseError& e) {
    f.fail("/configuration/sequence", fmt::format("not a shape: {}", organisms::escape_text(e.what())));
  }
  if (c.node_names.size() != tree.size()) {
    f.fail("/configuration/node_names", fmt::format("expected {} names (one per robot of {}), got {}", tree.size(),
                                                    quoted(c.sequence), c.node_names.size()));
  }
  try {
    tree.set_names(c.node_names);
  } catch (const std::invalid_argument& e) {
    f.fail("/configuration/node_names", organisms::escape_text(e.what()));
  }
  // The organism's robots are named f1, f2, ... only if they are free.
  for (std::size_t i = 0; i < c.node_names.size(); ++i) {
    const std::string& n = c.node_names[i];
    if (n.size() > 1 && n[0] == 'f' && n.find_first_not_of("0123456789", 1) == std::string::npos) {
      f.fail(fmt::format("/configuration/node_names/{}", i), fmt::format("{} is a free robot's name, not an organism robot's", quoted(n)));
    }
  }
  // A library name means that library shape (organisms/resolve.hpp), and a
  // sequence that sequence: the trace's sequence and robot names must be
  // theirs. Any other name is a shape file's own (`name:`), whose names are
  // checked against the file when `trace` finds it (trace_shape_file.hpp);
  // so is a recorded shape file's, whatever its name.
  const bool file_like = c.shape_file || c.shape.find('/') != std::string::npos ||
                         (c.shape.size() >= 6 && c.shape.ends_with(".shape"));
  if (!file_like) {
    std::optional<organisms::Tree> named;
    if (const auto lib = organisms::library_shape(c.shape)) {
      named = lib->tree;
    } else {
      try {
        named = organisms::parse_sequence(c.shape, organisms::kMaxRobots);
      } catch (const organisms::ParseError&) {
      }
    }
    if (named) check_names(c, *named, "the shape " + quoted(c.shape), quoted(c.shape), f);
  }
  return tree;
}

model::Instance instance_of(const TraceConfig& c, const Failer& f) {
  model::Instance inst;
  inst.target = target_of(c, f);
  const std::string cp = "/configuration";
  const auto strategy = model::parse_strategy(c.strategy);
  if (!strategy) f.fail(cp + "/strategy", fmt::format("unknown strategy {}", quoted(c.strategy)));
  const auto variant = model::parse_variant(c.variant);
  if (!variant) f.fail(cp + "/variant", fmt::format("unknown variant {}", quoted(c.variant)));
  const auto mutation = model::parse_mutation(c.mutation);
  if (!mutation) f.fail(cp + "/mutation", fmt::format("unknown mutation {}", quoted(c.mutation)));
  inst.protocol = {*strategy, *variant, *mutation};
  if (c.free_robots < 1 || c.free_robots > model::kMaxFreeRobots) {
    f.fail(cp + "/free_robots", fmt::format("expected 1 to {} free robots (what the model can hold), got {}",
                                            model::kMaxFreeRobots, c.free_robots));
  }
  inst.free_robots = c.free_robots;
  try {
    inst.faults = model::faults_for(inst.protocol, model::parse_faults(c.faults));
  } catch (const std::invalid_argument& e) {
    f.fail(cp + "/faults", organisms::escape_text(e.what()));
  }
  const auto world = model::parse_world(c.world);
  if (!world) f.fail(cp + "/world", fmt::format("unknown world {}", quoted(c.world)));
  inst.world = *world;
  inst.grid.socket = c.socket;
  inst.jostling = c.jostling;
  inst.stalled_keep_cell = c.stalled_keep_cell;
  const auto give_up = model::parse_docking_give_up(c.docking_give_up);
  if (!give_up) f.fail(cp + "/docking_give_up", fmt::format("unknown docking give-up {}", quoted(c.docking_give_up)));
  inst.docking_give_up = *give_up;
  return inst;
}

// ---------------------------------------------------------------------------
// Steps: the trace's against the model's.

std::string cell_text(const TraceCell& c) { return fmt::format("{} at ({}, {}) facing {}", c.robot, c.x, c.y, c.heading); }

std::string cells_text(const std::vector<TraceCell>& cells) {
  std::string s;
  for (const TraceCell& c : cells) s += (s.empty() ? "" : ", ") + cell_text(c);
  return organisms::escape_text(s.empty() ? "none" : s);
}

std::string message_text(const TraceMessage& m) {
  auto end = [](const std::string& robot, const std::string& face) {
    return face.empty() ? robot : fmt::format("{}'s {} face", robot, face);
  };
  return organisms::escape_text(fmt::format("{} from {} to {}{}", m.kind, end(m.sender, m.sender_face),
                                            end(m.receiver, m.receiver_face), m.delivered ? "" : " (lost)"));
}

std::string input_text(const TraceInput& in) {
  std::string s = fmt::format("{} {}", in.robot, in.event);
  if (!in.face.empty()) s += " on " + in.face;
  if (!in.in_position) s += " (not in position)";
  if (in.count) s += fmt::format(" count {}", *in.count);
  if (in.sequence) s += " sequence " + *in.sequence;
  s += " -> " + in.after;
  return organisms::escape_text(s);
}

bool same_cells(const TraceCell& a, const TraceCell& b) {
  return a.robot == b.robot && a.x == b.x && a.y == b.y && a.heading == b.heading;
}
bool same_cells(const std::vector<TraceCell>& a, const std::vector<TraceCell>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) { return same_cells(x, y); });
}
// `b` is the file's: its faces are optional (files written before them
// have none), but a face it gives must be the model's.
bool same_message(const TraceMessage& a, const TraceMessage& b) {
  return a.kind == b.kind && a.sender == b.sender && a.receiver == b.receiver && a.delivered == b.delivered &&
         (b.sender_face.empty() || a.sender_face == b.sender_face) &&
         (b.receiver_face.empty() || a.receiver_face == b.receiver_face);
}
bool same_input(const TraceInput& a, const TraceInput& b) {
  return a.robot == b.robot && a.event == b.event && a.face == b.face && a.in_position == b.in_position &&
         a.count == b.count && a.sequence == b.sequence && a.after == b.after;
}

/// How a step of the file differs from one the model writes: the first
/// field that differs (in the order a person reads a step) and how many
/// fields agree before it, to pick the model's step nearest the file's.
struct Difference {
  int agreeing = 0;       // fields equal before the first that differs
  std::string what;       // empty: the steps are the same
};

template <class T, class Same, class Text>
std::optional<std::string> list_difference(const char* name, const std::vector<T>& model, const std::vector<T>& file,
                                           Same same, Text text) {
  for (std::size_t k = 0; k < std::max(model.size(), file.size()); ++k) {
    if (k < model.size() && k < file.size() && same(model[k], file[k])) continue;
    if (k >= file.size()) return fmt::format("{} {}: expected {}, found none", name, k, text(model[k]));
    if (k >= model.size()) return fmt::format("{} {}: expected none, found {}", name, k, text(file[k]));
    return fmt::format("{} {}: expected {}, found {}", name, k, text(model[k]), text(file[k]));
  }
  return std::nullopt;
}

Difference difference(const TraceStep& model, const TraceStep& file, bool with_inputs) {
  Difference d;
  const std::string who = organisms::escape_text(file.robot);
  auto field = [&](bool equal, std::string what) {
    if (!d.what.empty()) return;
    if (equal) { ++d.agreeing; return; }
    d.what = std::move(what);
  };
  field(model.robot == file.robot, fmt::format("robot: expected {}, found {}", quoted(model.robot), quoted(file.robot)));
  field(model.before == file.before,
        fmt::format("robot {}'s state before: expected {}, found {}", who, quoted(model.before), quoted(file.before)));
  field(model.event == file.event,
        fmt::format("robot {}'s event: expected {}, found {}", who, quoted(model.event), quoted(file.event)));
  field(model.after == file.after,
        fmt::format("robot {}'s state after: expected {}, found {}", who, quoted(model.after), quoted(file.after)));
  // Optional in the file, as the messages' faces.
  field(file.fault.empty() || model.fault == file.fault,
        fmt::format("the fault step {} is: expected {}, found {}", file.index, quoted(model.fault), quoted(file.fault)));
  field(model.becomes == file.becomes,
        fmt::format("the node robot {} becomes: expected {}, found {}", who, quoted(model.becomes), quoted(file.becomes)));
  const auto messages = list_difference("message", model.messages, file.messages,
                                        [](const auto& a, const auto& b) { return same_message(a, b); }, message_text);
  field(!messages, messages.value_or(""));
  if (with_inputs) {
    const auto inputs = list_difference("input", model.inputs, file.inputs,
                                        [](const auto& a, const auto& b) { return same_input(a, b); }, input_text);
    field(!inputs, inputs.value_or(""));
  }
  const bool cells_equal = model.cells.has_value() == file.cells.has_value() &&
                           (!model.cells || same_cells(*model.cells, *file.cells));
  field(cells_equal, fmt::format("the organism's cells after the step: expected {}, found {}",
                                 model.cells ? cells_text(*model.cells) : "no change",
                                 file.cells ? cells_text(*file.cells) : "no change"));
  return d;
}

// ---------------------------------------------------------------------------
// Runs of the model that the trace's steps may be.

/// Every successor of one state with the core inputs of each: the model's
/// own successor relation, recording on (as the trace builder uses it).
class AllSuccessors final : public model::SuccessorSink {
 public:
  struct Successor {
    Words state;
    std::uint64_t label;
    std::vector<model::CoreInput> inputs;
  };
  explicit AllSuccessors(int words) : words_(words) {}
  bool wants_inputs() const override { return true; }
  void inputs(const std::vector<model::CoreInput>& in) override { pending_ = in; }
  void operator()(const std::uint64_t* words, model::Label label) override {
    list.push_back({Words(words, words + words_), label.pack(), std::move(pending_)});
    pending_.clear();
  }
  std::vector<Successor> list;

 private:
  int words_;
  std::vector<model::CoreInput> pending_;
};

/// The successors as the checker's engines see them (properties attached).
struct EngineSuccessors final : checker::SuccessorVisitor {
  std::vector<std::pair<std::uint64_t, checker::PropertyMask>> steps;  // label, step violations
  std::vector<Words> states;
  int words;
  explicit EngineSuccessors(int w) : words(w) {}
  void operator()(const std::uint64_t* s, std::uint64_t label, checker::PropertyMask violations) override {
    steps.emplace_back(label, violations);
    states.emplace_back(s, s + words);
  }
};

/// One run of the model that matches the trace so far.
struct Run {
  std::vector<Words> states;            // states[0] initial, states[i + 1] after step i
  std::vector<std::uint64_t> labels;
  detail::TraceStepWriter writer;
  std::optional<std::size_t> finished;  // the first state with the shape finished (liveness)
};

/// Why a run does not end as the property needs: where in the file, and what.
struct Refusal {
  std::string path = "/configuration/property";
  std::string what;
};

struct RunKey {
  Words state;
  Words loop_state;
  std::uint64_t last_label = 0;
  Words before_last;
  std::optional<std::size_t> finished;
  std::vector<std::pair<std::string, std::uint16_t>> roster;
  int issued = 0;  // the next newcomer's name
  auto operator<=>(const RunKey&) const = default;
};

std::string step_origin(std::size_t i) {
  return i == 0 ? std::string("the initial state") : fmt::format("the state step {} left", i - 1);
}

class Verifier {
 public:
  Verifier(const Trace& trace, const std::string& where, const TraceVerifyLimits& limits)
      : t_(trace), f_(where), limits_(limits), model_(instance_of(trace.config, f_)), system_(model_) {}

  TraceVerification run() {
    const auto property = safety_property(t_.config.property);
    const bool eventually = t_.config.property == kEventuallyAssembled;
    const bool always = t_.config.property == kAlwaysAssemblable;
    if (!property && !eventually && !always) f_.fail("/configuration/property", fmt::format("unknown property {}", quoted(t_.config.property)));
    if (t_.loop_start && !eventually) {
      f_.fail("/loop_start", fmt::format("a cycle (loop_start {}) is a counterexample to eventually-assembled only, "
                                         "not to {}: expected null", *t_.loop_start, quoted(t_.config.property)));
    }
    replay();
    if (property) return end_of_safety(*property);
    if (always) return end_of_always_assemblable();
    return end_of_eventually_assembled();
  }

 private:
  /// Follows the trace's steps through the model, keeping every run whose
  /// steps are written as the file's are.
  void replay() {
    Words init(static_cast<std::size_t>(model_.words()));
    model_.initial_state(init.data());
    model::Decoded d;
    model_.decode(init.data(), d);
    const std::vector<TraceCell> cells = detail::organism_cells(model_, d);
    if (!same_cells(cells, t_.initial_cells)) {
      f_.fail("/initial_cells", fmt::format("the initial organism: expected {}, found {}", cells_text(cells),
                                            cells_text(t_.initial_cells)));
    }
    runs_.push_back(Run{{init}, {}, detail::TraceStepWriter(model_, d), std::nullopt});
    if (system_.is_goal(init.data())) runs_.back().finished = 0;
    model::Decoded next;
    for (std::size_t i = 0; i < t_.steps.size(); ++i) {
      const TraceStep& want = t_.steps[i];
      std::vector<Run> matched;
      std::set<RunKey> seen;
      Difference nearest{-1, {}};
      std::set<std::string> movers;
      bool any_successor = false;
      for (const Run& r : runs_) {
        model_.decode(r.states.back().data(), d);
        AllSuccessors all(model_.words());
        model_.successors(d, model_.open_sites(d), all);
        for (AllSuccessors::Successor& s : all.list) {
          any_successor = true;
          model_.decode(s.state.data(), next);
          detail::TraceStepWriter writer = r.writer;
          const TraceStep got = writer.write(static_cast<int>(i), d, s.label, next, s.inputs);
          movers.insert(got.robot);
          const Difference diff = difference(got, want, t_.version >= 2);
          if (!diff.what.empty()) {
            if (diff.agreeing > nearest.agreeing) nearest = diff;
            continue;
          }
          Run run{r.states, r.labels, std::move(writer), r.finished};
          if (!run.finished && system_.is_goal(s.state.data())) run.finished = run.states.size();
          run.states.push_back(std::move(s.state));
          run.labels.push_back(s.label);
          if (!seen.insert(key_of(run)).second) continue;
          if (matched.size() == limits_.max_runs) { truncated_ = true; continue; }
          matched.push_back(std::move(run));
        }
      }
      if (matched.empty()) refuse_step(i, any_successor, nearest, movers);
      runs_ = std::move(matched);
    }
  }

  RunKey key_of(const Run& r) const {
    RunKey k;
    k.state = r.states.back();
    k.finished = r.finished;
    if (t_.loop_start && static_cast<std::size_t>(*t_.loop_start) < r.states.size()) k.loop_state = r.states[*t_.loop_start];
    if (!r.labels.empty()) {
      k.last_label = r.labels.back();
      k.before_last = r.states[r.states.size() - 2];
    }
    k.roster = r.writer.roster().entries();
    k.issued = r.writer.roster().issued();
    return k;
  }

  [[noreturn]] void refuse_step(std::size_t i, bool any_successor, const Difference& nearest,
                                const std::set<std::string>& movers) {
    const std::string path = fmt::format("/steps/{}", i);
    const std::string head = fmt::format("step {} is not a transition of the model from {}", i, step_origin(i));
    if (truncated_) {
      // Not a refusal we can stand by: some candidate runs were dropped.
      throw LimitReached{fmt::format("step {} matches none of the {} candidate runs kept (the limit); runs beyond it "
                                     "were not followed", i, limits_.max_runs)};
    }
    if (!any_successor) f_.fail(path, head + ": no step is possible there");
    if (nearest.agreeing == 0) {
      std::string list;
      for (const std::string& m : movers) list += (list.empty() ? "" : ", ") + organisms::escape_text(m);
      f_.fail(path, fmt::format("{}: robot {} has no step there; the robots that can move are {}", head,
                                quoted(t_.steps[i].robot), list));
    }
    f_.fail(path, fmt::format("{}: {}", head, nearest.what));
  }

  // -------------------------------------------------------------------------
  // The end of the trace.

  struct Ending {
    checker::Expansion expansion;
    EngineSuccessors successors;
  };
  Ending expand(const Words& state, checker::PropertyMask undecided = properties::kAllSafety) const {
    Ending e{{}, EngineSuccessors(model_.words())};
    e.expansion = expander_->expand(state.data(), e.successors, undecided);
    return e;
  }

  TraceVerification end_of_safety(properties::PropertyId p) {
    const checker::PropertyMask bit = properties::bit(p);
    const std::string name(properties::info(p).name);
    Refusal refusal;
    for (const Run& r : runs_) {
      const Ending end = expand(r.states.back(), bit);
      model::Decoded d;
      model_.decode(r.states.back().data(), d);
      std::string why;
      // A step can violate the property and lead into a state that violates
      // it too; the engine then names the step (it meets step violations one
      // level earlier), another tool may name the state. Either is the truth.
      std::string why_step;
      if (p == properties::PropertyId::NoDeadlock) {
        if (!end.successors.steps.empty()) {
          refusal.what = fmt::format("the last state does not violate no-deadlock: {} steps are possible there",
                                     end.successors.steps.size());
          continue;
        }
        if (end.expansion.final) {
          refusal.what = "the last state does not violate no-deadlock: the run ends there with the shape finished";
          continue;
        }
        why = system_.evaluator().explain(p, d, model_.open_sites(d), nullptr);
      } else {
        if (!r.labels.empty() && last_step_violates(r, bit)) {
          model::Decoded src;
          model_.decode(r.states[r.states.size() - 2].data(), src);
          const model::Label label = model::Label::unpack(r.labels.back());
          why_step = system_.evaluator().explain(p, src, model_.open_sites(src), &label);
        }
        if (end.expansion.state_violations & bit) {
          why = system_.evaluator().explain(p, d, model_.open_sites(d), nullptr);
        } else if (!why_step.empty()) {
          why = why_step;
        } else {
          refusal.what = fmt::format("neither the last state nor the last step violates {}", name);
          continue;
        }
      }
      if (why != t_.violation && (why_step.empty() || why_step != t_.violation)) {
        refusal = {"/violation", fmt::format("the reason: expected {}, found {}", quoted(why), quoted(t_.violation))};
        continue;
      }
      return {true, fmt::format("verified: {} steps of the model from its initial state, ending in a violation of {}",
                                t_.steps.size(), name)};
    }
    refuse_end(refusal);
  }

  bool last_step_violates(const Run& r, checker::PropertyMask bit) const {
    const Ending from = expand(r.states[r.states.size() - 2], 0);
    for (std::size_t k = 0; k < from.successors.steps.size(); ++k) {
      if (from.successors.steps[k].first == r.labels.back() && from.successors.states[k] == r.states.back() &&
          (from.successors.steps[k].second & bit)) {
        return true;
      }
    }
    return false;
  }

  TraceVerification end_of_eventually_assembled() {
    Refusal refusal;
    for (const Run& r : runs_) {
      if (r.finished) {
        refusal.what = *r.finished == 0 ? std::string("the initial state already has the shape finished")
                                        : fmt::format("the run has the shape finished after step {}: it is no "
                                                      "counterexample to eventually-assembled", *r.finished - 1);
        continue;
      }
      if (t_.loop_start) {
        const auto start = static_cast<std::size_t>(*t_.loop_start);
        if (r.states.back() != r.states[start]) {
          refusal = {"/loop_start", fmt::format("the last step does not return to the state step {} starts from, "
                                                "so the steps from {} are no cycle", start, start)};
          continue;
        }
        check_lasso_sentence(start, t_.steps.size() - start);
        const std::string_view fairness = claimed_fairness();
        if (const auto starved = unserved_class(r, start, fairness)) {
          refusal = {"/violation", fmt::format("the cycle from step {} is not {} fair as the trace says: a step of "
                                               "{} is enabled {} on it and never taken", start, fairness, *starved,
                                               fairness == "weakly" ? "all along" : "somewhere")};
          continue;
        }
        return {true, fmt::format("verified: {} steps of the model from its initial state; steps {} to {} are a cycle "
                                  "that never finishes the shape{}",
                                  t_.steps.size(), start, t_.steps.size() - 1,
                                  fairness.empty() ? "" : fmt::format(" and is {} fair", fairness))};
      }
      const Ending end = expand(r.states.back(), 0);
      if (!end.successors.steps.empty()) {
        refusal.what = fmt::format("the run neither stops nor cycles: {} steps are possible in the last state, "
                                   "and loop_start is null", end.successors.steps.size());
        continue;
      }
      check_sentence(checker::kStopsShort);
      return {true, fmt::format("verified: {} steps of the model from its initial state, ending where no step is "
                                "possible and the shape is not finished", t_.steps.size())};
    }
    refuse_end(refusal);
  }

  /// The fairness the checker's sentence on a lasso claims
  /// (checker/src/liveness_fair.cpp): "weakly", "strongly" or "" (none).
  std::string_view claimed_fairness() const {
    if (t_.violation.ends_with("(weakly fair)")) return "weakly";
    if (t_.violation.ends_with("(strongly fair)")) return "strongly";
    return "";
  }

  /// A fairness class the cycle of r (states from `start` on) owes and never
  /// serves, named by the robot whose step it is: weakly, one enabled in
  /// every state of the cycle; strongly, one enabled in any. The classes are
  /// the checker's (ProtocolSystem::fairness_class).
  std::optional<std::string> unserved_class(const Run& r, std::size_t start, std::string_view fairness) const {
    if (fairness.empty()) return std::nullopt;
    std::set<std::uint32_t> taken;
    for (std::size_t i = start; i < r.labels.size(); ++i) taken.insert(system_.fairness_class(r.labels[i]));
    struct Enabled {
      std::size_t states = 0;   // cycle states in which the class is enabled
      std::size_t where = 0;    // one of them, and a step of the class there
      std::uint64_t label = 0;
    };
    std::map<std::uint32_t, Enabled> enabled;
    const std::size_t cycle = r.states.size() - 1 - start;  // the last state repeats the first
    for (std::size_t i = start; i + 1 < r.states.size(); ++i) {
      const Ending e = expand(r.states[i], 0);
      std::set<std::uint32_t> here;
      for (const auto& [label, violations] : e.successors.steps) {
        const std::uint32_t c = system_.fairness_class(label);
        if (c == checker::TransitionSystem::kUnconstrained || !here.insert(c).second) continue;  // a fault is never owed
        Enabled& en = enabled.try_emplace(c, Enabled{0, i, label}).first->second;
        ++en.states;
      }
    }
    for (const auto& [c, en] : enabled) {
      const bool owed = fairness == "weakly" ? en.states == cycle : true;
      if (!owed || taken.count(c)) continue;
      model::Decoded d;
      model_.decode(r.states[en.where].data(), d);
      const model::Label label = model::Label::unpack(en.label);
      const bool free = model::taken_by_free_robot(label);
      const std::string who = free ? "a free robot" : model_.instance().target.display_name(label.actor);
      const model::StepNote note = model::describe_step(model_, d, label, who);
      return organisms::escape_text(fmt::format("{} ({})", who, note.event));
    }
    return std::nullopt;
  }

  /// AG EF goal is violated where no goal state is reachable: explores from
  /// the last state, within limits_.max_states.
  TraceVerification end_of_always_assemblable() {
    Refusal refusal;
    bool limited = false;
    for (const Run& r : runs_) {
      std::unordered_set<std::string> seen;
      std::deque<std::pair<Words, std::uint64_t>> queue;  // state, depth
      auto key = [](const Words& w) { return std::string(reinterpret_cast<const char*>(w.data()), w.size() * sizeof(std::uint64_t)); };
      seen.insert(key(r.states.back()));
      queue.emplace_back(r.states.back(), 0);
      std::optional<std::uint64_t> goal_depth;
      while (!queue.empty() && !goal_depth) {
        auto [state, depth] = std::move(queue.front());
        queue.pop_front();
        if (system_.is_goal(state.data())) { goal_depth = depth; break; }
        if (seen.size() >= limits_.max_states) { limited = true; break; }
        const Ending e = expand(state, 0);
        for (const Words& s : e.successors.states) {
          if (seen.insert(key(s)).second) queue.emplace_back(s, depth + 1);
        }
      }
      if (goal_depth) {
        refusal.what = *goal_depth == 0
                           ? std::string("the last state has the shape finished")
                           : fmt::format("the finished shape is reachable from the last state in {} steps", *goal_depth);
        continue;
      }
      if (limited) continue;
      check_sentence(checker::kNoLongerAssemblable);
      return {true, fmt::format("verified: {} steps of the model from its initial state, ending where the finished "
                                "shape can no longer be reached ({} states explored from there)",
                                t_.steps.size(), seen.size())};
    }
    if (limited) {
      return {false, fmt::format("unverified: limit: every step is a transition of the model, but the {} states "
                                 "explored from the last state (the limit) reach no finished shape and do not "
                                 "exhaust what is reachable, so always-assemblable's violation is not shown",
                                 limits_.max_states)};
    }
    refuse_end(refusal);
  }

  /// A lasso's sentence is the checker's for its cycle, with one of its
  /// fairness clauses (or none); the clause itself is checked on the cycle.
  void check_lasso_sentence(std::size_t start, std::size_t cycle) const {
    using checker::Fairness;
    for (const Fairness f : {Fairness::None, Fairness::Weak, Fairness::Strong}) {
      if (t_.violation == checker::lasso_sentence(start, cycle, f)) return;
    }
    f_.fail("/violation", fmt::format("the reason: expected {} (and its fairness clause, if any), found {}",
                                      quoted(checker::lasso_sentence(start, cycle, Fairness::None)), quoted(t_.violation)));
  }

  /// A liveness counterexample's sentence is the checker's, word for word
  /// (a made-up one would print under "verified").
  void check_sentence(std::string_view expected) const {
    if (t_.violation != expected) {
      f_.fail("/violation", fmt::format("the reason: expected {}, found {}", quoted(std::string(expected)), quoted(t_.violation)));
    }
  }

  [[noreturn]] void refuse_end(const Refusal& why) const {
    if (truncated_) {
      throw LimitReached{fmt::format("no run among the {} candidates kept (the limit) ends in a violation; runs "
                                     "beyond it were not followed", limits_.max_runs)};
    }
    if (why.path == "/configuration/property") {
      f_.fail(why.path, fmt::format("the trace does not end in a violation of {}: {}", quoted(t_.config.property), why.what));
    }
    f_.fail(why.path, why.what);
  }

 public:
  /// A limit stopped the replay before anything was shown wrong.
  struct LimitReached {
    std::string what;
  };

 private:
  const Trace& t_;
  Failer f_;
  TraceVerifyLimits limits_;
  model::AbstractModel model_;
  checker::ProtocolSystem system_;
  std::unique_ptr<checker::Expander> expander_ = system_.make_expander();
  std::vector<Run> runs_;
  bool truncated_ = false;
};

}  // namespace

TraceVerification verify_trace(const Trace& trace, const std::string& where, const TraceVerifyLimits& limits,
                               const organisms::Shape* shape_file) {
  if (shape_file != nullptr) {
    const std::string file = "the shape file " + quoted(shape_file->origin);
    check_names(trace.config, shape_file->tree, file, file, Failer(where));
  }
  try {
    return Verifier(trace, where, limits).run();
  } catch (const model::ModelError& e) {
    Failer(where).fail("/configuration", fmt::format("the model refuses this instance: {}", organisms::escape_text(e.what())));
  } catch (const Verifier::LimitReached& limit) {
    return {false, "unverified: limit: " + limit.what};
  }
}

}  // namespace morphcheck::reports
