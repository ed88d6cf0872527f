#include "morphcheck/checker/liveness.hpp"
#include "morphcheck/checker/symmetry.hpp"

#include <stdexcept>

#include "graph.hpp"
#include "liveness_fair.hpp"
#include "liveness_metrics.hpp"

namespace morphcheck::checker {

std::string_view to_string(Fairness f) {
  switch (f) {
    case Fairness::None: return "none";
    case Fairness::Weak: return "weak";
    case Fairness::Strong: return "strong";
  }
  return "?";
}

std::optional<Fairness> parse_fairness(std::string_view word) {
  if (word == "none") return Fairness::None;
  if (word == "weak") return Fairness::Weak;
  if (word == "strong") return Fairness::Strong;
  return std::nullopt;
}

namespace {

/// AG EF goal: the first state in breadth-first order (so one nearest the
/// initial state) from which no goal state is reachable.
LivenessOutcome always_assemblable(const detail::ExploredGraph& g, const std::vector<detail::VertexId>& dist,
                                   bool want_trace) {
  LivenessOutcome o{std::string(kAlwaysAssemblable), Verdict::Holds, std::nullopt, {}};
  for (detail::VertexId v = 0; v < g.size(); ++v) {
    if (dist[v] != detail::kNoVertex) continue;
    o.verdict = Verdict::Violated;
    o.reason = kNoLongerAssemblable;
    if (want_trace) {
      std::vector<detail::VertexId> path;
      std::vector<std::uint64_t> labels;
      detail::tree_path(g, v, path, labels);
      o.trace = detail::make_counterexample(g, path, labels);
    }
    break;
  }
  return o;
}

/// always-assemblable refuted on the way by a dead end that is not a goal
/// (SafetyWatch::refute_by_dead_end). That happens only when no trace is
/// wanted (its own trace is the nearest state without a way to completion,
/// which needs the backward search), so the outcome carries none.
LivenessOutcome refuted_by_dead_end() {
  return {std::string(kAlwaysAssemblable), Verdict::Violated, std::nullopt,
          "from the last state of the trace the finished shape can no longer be reached"};
}

/// The liveness verdicts on an explored graph.
LivenessResult decide(const detail::ExploredGraph& g, const LivenessDef& what) {
  LivenessResult r;
  r.fairness = what.fairness;
  r.stats.states = g.parent.size();
  r.stats.edges = g.edge_count();
  r.stats.graph_bytes = g.bytes();
  r.stats.seconds = g.seconds;
  r.exhausted = g.complete;
  auto add_unknown = [&](std::string_view name) { r.outcomes.push_back({std::string(name), Verdict::Incomplete, std::nullopt, {}}); };
  if ((g.edges_dropped && g.complete) || g.stopped_when_decided) {
    // Only always-assemblable is asked (a lean graph), and a dead end
    // refuted it: nothing on the graph is left to decide.
    r.outcomes.push_back(refuted_by_dead_end());
    return r;
  }
  if (!g.complete) {
    // A partial graph decides nothing: a state not yet expanded might lead
    // anywhere.
    r.incomplete_reason = g.incomplete_reason;
    if (what.always_assemblable) add_unknown(kAlwaysAssemblable);
    if (what.eventually_assembled) add_unknown(kEventuallyAssembled);
    return r;
  }
  for (std::uint8_t goal : g.goal) r.stats.goal_states += goal;
  const std::vector<detail::VertexId> dist = detail::distance_to_goal(g);
  if (what.always_assemblable) r.outcomes.push_back(always_assemblable(g, dist, what.want_traces));
  if (what.eventually_assembled) {
    detail::FairRunResult run = detail::find_unfinished_fair_run(g, what.fairness, what.want_traces);
    LivenessOutcome o{std::string(kEventuallyAssembled), run.violated ? Verdict::Violated : Verdict::Holds,
                      std::move(run.trace), std::move(run.reason)};
    r.outcomes.push_back(std::move(o));
  }
  if (what.metrics) r.metrics = detail::completion_metrics(g, dist);
  return r;
}

detail::EdgeForm form_for(const LivenessDef& what) {
  return what.eventually_assembled || what.metrics ? detail::EdgeForm::Full : detail::EdgeForm::Lean;
}

std::uint32_t tree_depth(const detail::ExploredGraph& g, detail::VertexId v) {
  std::uint32_t d = 0;
  for (; g.parent[v] != detail::kNoVertex; v = g.parent[v]) ++d;
  return d;
}

/// The breadth-first engine's result, from the hits the exploration noted.
CheckResult safety_result(const TransitionSystem& system, const CheckDef& def, const detail::ExploredGraph& g,
                          const detail::SafetyWatch& watch) {
  CheckResult r;
  r.exhausted = g.complete;
  r.incomplete_reason = g.complete ? std::string{} : g.incomplete_reason;
  r.stats.states = g.parent.size();
  r.stats.transitions = g.transitions;
  r.stats.depth = g.parent.empty() ? 0 : tree_depth(g, static_cast<detail::VertexId>(g.parent.size() - 1));
  r.stats.seconds = g.seconds;
  r.stats.bytes_per_state = static_cast<double>(g.bytes()) / static_cast<double>(std::max<std::size_t>(1, g.parent.size()));
  r.stats.peak_memory_bytes = g.bytes();
  r.stats.threads = 1;
  r.stats.state_words = system.words();
  for (int p = 0; p < 32; ++p) {
    if (!(watch.wanted & (PropertyMask{1} << p))) continue;
    PropertyOutcome o;
    o.property = p;
    const auto& hit = watch.first[static_cast<std::size_t>(p)];
    if (hit) {
      o.verdict = Verdict::Violated;
      o.depth = tree_depth(g, hit->state);
      if (def.want_traces) {
        std::vector<detail::VertexId> path;
        std::vector<std::uint64_t> labels;
        detail::tree_path(g, hit->state, path, labels);
        Counterexample cx = detail::make_counterexample(g, path, labels);
        if (hit->label) {
          cx.labels.push_back(*hit->label);
          cx.states.push_back(hit->successor);
          cx.ends_with_violating_step = true;
        }
        o.trace = std::move(cx);
      }
    } else {
      o.verdict = g.complete ? Verdict::Holds : Verdict::Incomplete;
    }
    r.outcomes.push_back(std::move(o));
  }
  return r;
}

}  // namespace

LivenessResult check_liveness(const TransitionSystem& system, const CheckDef& def, const LivenessDef& what) {
  return decide(detail::explore_graph(system, def, form_for(what)), what);
}

SafetyAndLiveness check_safety_and_liveness(const TransitionSystem& system, const CheckDef& def, const LivenessDef& what) {
  if (what.symmetry != nullptr) {
    // The quotient by a mirror automorphism g is bisimilar to the system
    // for every mirror-invariant proposition, so it keeps the safety
    // verdicts and AG EF goal (docs/checker.md, "Sweeps"); not fairness,
    // whose classes g moves, nor the metrics, which count paths.
    if (form_for(what) != detail::EdgeForm::Lean) {
      throw std::invalid_argument("the symmetry reduction decides always-assemblable but not eventually-assembled or the metrics");
    }
    if (def.reduction || def.symmetry != nullptr) {
      throw std::invalid_argument("the sweep's symmetry reduction combines with no other reduction");
    }
    const auto quotient = quotient_system(system, *what.symmetry);
    LivenessDef inner = what;
    inner.symmetry = nullptr;
    SafetyAndLiveness out = check_safety_and_liveness(*quotient, def, inner);
    for (PropertyOutcome& o : out.safety.outcomes) {
      if (o.trace) o.trace = lift_counterexample(system, *what.symmetry, *o.trace, PropertyMask{1} << o.property);
    }
    for (LivenessOutcome& o : out.liveness.outcomes) {
      if (o.trace) o.trace = lift_counterexample(system, *what.symmetry, *o.trace, 0);
    }
    out.up_to_symmetry = true;
    return out;
  }
  detail::SafetyWatch watch;
  watch.wanted = def.properties & system.properties();
  watch.deadlock = system.deadlock_property() & watch.wanted;
  // always-assemblable's own trace is the nearest state without a way to
  // completion, which needs the backward search; without a trace any dead
  // end short of the goal decides it.
  watch.refute_by_dead_end = what.always_assemblable && form_for(what) == detail::EdgeForm::Lean && !what.want_traces;
  watch.stop_when_decided = watch.refute_by_dead_end && what.stop_when_decided;
  // One set of arrays per thread (a sweep's job), reused by its next case.
  thread_local detail::GraphBuffers buffers;
  detail::ExploredGraph g =
      detail::explore_graph(system, def, form_for(what), &watch, what.reuse_buffers ? &buffers : nullptr);
  SafetyAndLiveness out;
  out.safety = safety_result(system, def, g, watch);
  out.liveness = decide(g, what);
  out.stopped_when_decided = g.stopped_when_decided;
  if (what.reuse_buffers) buffers.take_from(g);
  return out;
}

}  // namespace morphcheck::checker
