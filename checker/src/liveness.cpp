#include "morphcheck/checker/liveness.hpp"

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
    o.reason = "from the last state of the trace the finished shape can no longer be reached";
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

}  // namespace

LivenessResult check_liveness(const TransitionSystem& system, const CheckDef& def, const LivenessDef& what) {
  LivenessResult r;
  r.fairness = what.fairness;
  const detail::ExploredGraph g = detail::explore_graph(system, def);
  r.stats.states = g.parent.size();
  r.stats.edges = boost::num_edges(g.graph);
  r.stats.graph_bytes = g.bytes();
  r.stats.seconds = g.seconds;
  r.exhausted = g.complete;
  auto add_unknown = [&](std::string_view name) { r.outcomes.push_back({std::string(name), Verdict::Incomplete, std::nullopt, {}}); };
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

}  // namespace morphcheck::checker
