#include "sweep_case.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "atomic_write.hpp"
#include "commands.hpp"
#include "instance_options.hpp"
#include "morphcheck/checker/bfs.hpp"
#include "morphcheck/checker/liveness.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/checker/symmetry.hpp"
#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/organisms/shape_analysis.hpp"
#include "morphcheck/properties/property.hpp"
#include "morphcheck/reports/liveness_report.hpp"
#include "morphcheck/reports/trace_builder.hpp"

namespace morphcheck::cli {

namespace {

std::string file_word(std::string s) {
  for (char& ch : s) if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-') ch = '_';
  return s;
}

std::string trace_path(const std::string& dir, const checker::SweepCase& c) {
  const auto& k = c.config;
  return (std::filesystem::path(dir) /
          fmt::format("n{}-{}-{}-{}-{}-k{}-{}.json", c.robots, c.sequence.empty() ? "seed" : c.sequence, k.strategy,
                      k.variant, k.world, k.free_robots, file_word(k.faults)))
      .string();
}

}  // namespace

std::optional<std::string> condemned_by_geometry(const organisms::Tree& tree, const std::string& strategy) {
  organisms::AnalysisOptions quick;
  quick.explain = false;
  const organisms::ShapeAnalysis a = organisms::analyse_shape(tree, quick);
  const bool single = strategy == "single";
  if (a.embeddable && (single ? a.single_entry_open : a.multiple_entries_open)) return std::nullopt;
  // Condemned: run again with explanations, for the sentence (rare, so the cost is fine).
  const organisms::ShapeAnalysis why = organisms::analyse_shape(tree);
  if (!why.embeddable) return "not embeddable: " + organisms::describe(*why.collision, tree);
  const auto& closure = single ? why.single_entry_closure : why.multiple_entries_closure;
  return fmt::format("{} entry: a site closes: {}", single ? "single" : "multiple",
                     closure ? organisms::describe(*closure, tree) : std::string("a site is closed when its robot comes"));
}

void run_sweep_case(const organisms::Tree& tree, const SweepCaseDef& sd, checker::SweepCase& c) {
  const auto start = std::chrono::steady_clock::now();
  auto finish = [&] { c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  if (auto why = condemned_by_geometry(tree, c.config.strategy)) {
    c.status = checker::CaseStatus::Condemned;
    c.reason = *why;
    finish();
    return;
  }
  const auto strategy = model::parse_strategy(c.config.strategy);
  InstanceOptions io;
  io.variant = c.config.variant;
  io.free_robots = c.config.free_robots;
  io.faults = c.config.faults;
  io.world = c.config.world;
  io.docking_give_up = sd.docking_give_up;
  std::unique_ptr<model::AbstractModel> model;
  try {
    model = std::make_unique<model::AbstractModel>(build_instance(io, tree, *strategy));
  } catch (const model::ModelError& e) {
    c.status = checker::CaseStatus::Error;
    c.reason = e.what();
    finish();
    return;
  }
  const checker::ProtocolSystem system(*model);
  checker::CheckDef def = sd.def;
  def.threads = 1;
  def.want_traces = true;  // a violated case needs its sentence; the replay costs only then
  def.on_progress = nullptr;
  // With a liveness property, one exploration decides safety and liveness
  // (the liveness engine's graph); without, the breadth-first engine alone.
  // A self-mirror shape under multiple entries is searched up to its
  // mirror image (docs/checker.md, "Sweeps"): the model says where it has
  // the automorphism; eventually-assembled (fairness) rules it out.
  std::string no_symmetry;
  const auto symmetry = sd.symmetry && !sd.liveness.eventually_assembled ? checker::mirror_symmetry(*model, no_symmetry)
                                                                          : nullptr;
  checker::CheckResult safety;
  std::optional<checker::LivenessResult> live;
  if (sd.liveness.any()) {
    checker::LivenessDef what = liveness_def(sd.liveness, def, false);
    // A liveness trace is only ever written or replayed; without either,
    // a dead end short of the goal decides always-assemblable, and the
    // search may stop once everything is violated (docs/checker.md, "Sweeps").
    const bool traces_used = !sd.traces_dir.empty() || sd.replays != nullptr;
    what.want_traces = traces_used || sd.explore_all;
    what.stop_when_decided = !traces_used && !sd.explore_all;
    what.reuse_buffers = true;
    what.symmetry = symmetry.get();
    checker::SafetyAndLiveness both = checker::check_safety_and_liveness(system, def, what);
    safety = std::move(both.safety);
    live = std::move(both.liveness);
    c.stopped_when_decided = both.stopped_when_decided;
  } else {
    def.symmetry = symmetry.get();
    safety = checker::breadth_first_search(system, def);
  }
  c.states_up_to_mirror = symmetry != nullptr;

  c.states = safety.stats.states;
  std::string incomplete_reason = safety.incomplete_reason;
  std::optional<reports::Trace> trace;
  for (const auto& o : safety.outcomes) {
    const auto property = static_cast<properties::PropertyId>(o.property);
    const std::string name(properties::info(property).name);
    c.verdicts.push_back({name, o.verdict});
    if (o.verdict == checker::Verdict::Violated && c.property.empty()) {
      c.property = name;
      if (o.trace) {
        trace = reports::build_trace(system, *o.trace, property, tree.sequence());
        c.reason = trace->violation;
      } else {
        c.reason = fmt::format("violated at depth {}", o.depth);
      }
    }
  }
  if (live) {
    c.states = std::max<std::uint64_t>(c.states, live->stats.states);
    if (incomplete_reason.empty()) incomplete_reason = live->incomplete_reason;
    for (const auto& o : live->outcomes) {
      c.verdicts.push_back({o.property, o.verdict});
      if (o.verdict == checker::Verdict::Violated && c.property.empty()) {
        c.property = o.property;
        c.reason = o.reason;
        if (o.trace) trace = reports::build_liveness_trace(system, o, tree.sequence());
      }
    }
  }
  if (!c.property.empty()) {
    c.status = checker::CaseStatus::Violated;
    if (trace && sd.replays != nullptr) sd.replays->replay(*trace, tree.sequence());
    if (trace && !sd.traces_dir.empty()) {
      c.trace_file = trace_path(sd.traces_dir, c);
      write_file_atomically(c.trace_file, reports::trace_to_json(*trace));
    }
  } else {
    c.status = checker::CaseStatus::Holds;
    for (const auto& v : c.verdicts) {
      if (v.verdict != checker::Verdict::Incomplete) continue;
      c.status = checker::CaseStatus::Incomplete;
      c.property = v.property;
      c.reason = incomplete_reason.empty() ? "the search stopped" : incomplete_reason;
      break;
    }
  }
  finish();
}

}  // namespace morphcheck::cli
