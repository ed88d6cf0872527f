#include "liveness_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "graph_scc.hpp"
#include "liveness_fair.hpp"

namespace morphcheck::checker::detail {

std::vector<VertexId> distance_to_goal(const ExploredGraph& g) {
  const std::size_t n = g.size();
  // The reverse graph, as row starts and sources (the graph is forward only).
  HugeVector<VertexId> start(n + 1, 0);
  g.for_each_edge([&](VertexId, VertexId t) { ++start[t + 1]; });
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  HugeVector<VertexId> source(start.back());
  HugeVector<VertexId> fill(start.begin(), start.end() - 1);
  g.for_each_edge([&](VertexId s, VertexId t) { source[fill[t]++] = s; });
  std::vector<VertexId> dist(n, kNoVertex);
  std::deque<VertexId> queue;
  for (VertexId v = 0; v < n; ++v) if (g.goal[v]) { dist[v] = 0; queue.push_back(v); }
  while (!queue.empty()) {
    const VertexId w = queue.front();
    queue.pop_front();
    for (VertexId i = start[w]; i < start[w + 1]; ++i) {
      const VertexId u = source[i];
      if (dist[u] != kNoVertex) continue;
      dist[u] = dist[w] + 1;
      queue.push_back(u);
    }
  }
  return dist;
}

namespace {

/// Fewest rounds: a 0-1 breadth-first search from the initial state to a
/// goal, through vertices that can still finish.
std::optional<std::uint32_t> fewest_rounds(const ExploredGraph& g, const std::vector<VertexId>& dist) {
  constexpr std::uint32_t kInf = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> best(g.size(), kInf);
  std::deque<VertexId> queue{0};
  best[0] = 0;
  while (!queue.empty()) {
    const VertexId u = queue.front();
    queue.pop_front();
    if (g.goal[u]) continue;  // a run ends at its first goal state
    for (const auto& e : boost::make_iterator_range(boost::out_edges(u, g.graph))) {
      const VertexId w = boost::target(e, g.graph);
      if (dist[w] == kNoVertex) continue;
      const std::uint32_t c = best[u] + g.graph[e].round;
      if (c >= best[w]) continue;
      best[w] = c;
      if (g.graph[e].round) queue.push_back(w); else queue.push_front(w);
    }
  }
  std::uint32_t out = kInf;
  for (VertexId v = 0; v < g.size(); ++v) if (g.goal[v]) out = std::min(out, best[v]);
  if (out == kInf) return std::nullopt;
  return out;
}

/// Most rounds over the runs that finish: a longest path on the components
/// of the vertices that can still finish (goal vertices end a run, so their
/// steps are left out). A round step inside a component would make it
/// unbounded: nullopt.
std::optional<std::uint32_t> most_rounds(const ExploredGraph& g, const std::vector<VertexId>& dist) {
  std::vector<std::uint8_t> keep(g.size(), 0);
  for (VertexId v = 0; v < g.size(); ++v) keep[v] = dist[v] != kNoVertex ? 1 : 0;
  std::vector<VertexId> comp;
  const auto members = components(g, keep, g.goal, comp);
  // Tarjan numbers components in reverse topological order: every component
  // a step leads to has a smaller number, so one pass in increasing order.
  std::vector<std::int64_t> longest(members.size(), -1);  // -1: no goal reachable
  for (std::size_t c = 0; c < members.size(); ++c) {
    std::int64_t best = -1;
    for (VertexId u : members[c]) {
      if (g.goal[u]) { best = std::max<std::int64_t>(best, 0); continue; }
      for (const auto& e : boost::make_iterator_range(boost::out_edges(u, g.graph))) {
        const VertexId w = boost::target(e, g.graph);
        if (!keep[w]) continue;
        if (comp[w] == c) {
          if (g.graph[e].round) return std::nullopt;
          continue;
        }
        if (longest[comp[w]] >= 0) best = std::max(best, longest[comp[w]] + g.graph[e].round);
      }
    }
    longest[c] = best;
  }
  if (!keep[0] || longest[comp[0]] < 0) return std::nullopt;
  return static_cast<std::uint32_t>(longest[comp[0]]);
}

/// E[v] = 1 + mean of E over v's successors, E = 0 at a goal: Gauss-Seidel
/// sweeps in decreasing id order (ids are breadth-first from the initial
/// state, so that order tends to follow the flow of values back from the goal).
double expected_steps(const ExploredGraph& g, const std::vector<std::uint8_t>& live, std::uint32_t& iterations) {
  std::vector<double> e(g.size(), 0.0);
  constexpr std::uint32_t kMaxSweeps = 1'000'000;
  constexpr double kTolerance = 1e-10;
  for (iterations = 1; iterations <= kMaxSweeps; ++iterations) {
    double change = 0;
    for (VertexId v = static_cast<VertexId>(g.size()); v-- > 0;) {
      if (!live[v]) continue;
      double sum = 0;
      std::size_t n = 0;
      for (const auto& edge : boost::make_iterator_range(boost::out_edges(v, g.graph))) {
        sum += e[boost::target(edge, g.graph)];
        ++n;
      }
      const double next = 1.0 + sum / static_cast<double>(n);
      change = std::max(change, std::abs(next - e[v]) / std::max(1.0, next));
      e[v] = next;
    }
    if (change < kTolerance) break;
  }
  return e[0];
}

}  // namespace

CompletionMetrics completion_metrics(const ExploredGraph& g, const std::vector<VertexId>& dist) {
  CompletionMetrics m;
  m.computed = true;
  if (g.size() == 0) return m;
  if (dist[0] != kNoVertex) {
    m.fewest_steps = dist[0];
    m.fewest_rounds = fewest_rounds(g, dist);
    m.most_rounds = most_rounds(g, dist);
  }
  // Completion is almost sure under a random scheduler exactly when every
  // state a run can be in before finishing can still finish (a finite
  // absorbing chain); then the expected steps are finite.
  const std::vector<std::uint8_t> live = before_goal(g);
  m.almost_sure = dist[0] != kNoVertex;
  for (VertexId v = 0; v < g.size() && m.almost_sure; ++v) m.almost_sure = !live[v] || dist[v] != kNoVertex;
  if (!m.almost_sure) {
    m.expected_steps = std::numeric_limits<double>::infinity();
    return m;
  }
  m.expected_steps = g.goal[0] ? 0.0 : expected_steps(g, live, m.iterations);
  return m;
}

}  // namespace morphcheck::checker::detail
