#include "liveness_fair.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <unordered_map>
#include <unordered_set>

#include "graph_scc.hpp"
#include "morphcheck/checker/liveness.hpp"

namespace morphcheck::checker::detail {

namespace {

/// The fairness classes of the steps enabled in v (in the whole system, so
/// steps into the goal or out of the component count as enabled). Steps no
/// constraint covers (faults: TransitionSystem::kUnconstrained) are left out,
/// so no fairness ever owes one.
std::vector<std::uint32_t> enabled_classes(const ExploredGraph& g, VertexId v) {
  std::vector<std::uint32_t> out;
  for (const auto& e : boost::make_iterator_range(boost::out_edges(v, g.graph))) {
    if (g.graph[e].fairness != TransitionSystem::kUnconstrained) out.push_back(g.graph[e].fairness);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// A set of vertices that carries a fair cycle: strongly connected with an
/// edge inside, and each class it must serve served.
struct FairSet {
  std::vector<VertexId> members;
};

enum class Check { Fair, Unfair, Refine };

/// Decides one strongly connected component C (members, with comp marking
/// it). Weak fairness (justice): every class enabled in every state of C is
/// taken on an edge inside C; then the cycle through all of C is fair, and
/// otherwise no cycle in C is. Strong fairness (compassion): every class
/// enabled anywhere in C is taken inside C; otherwise the states enabling an
/// untaken class cannot be on a fair cycle, and `refined` is what is left.
Check check_component(const ExploredGraph& g, const std::vector<VertexId>& members, const std::vector<VertexId>& comp,
                      Fairness fairness, std::vector<VertexId>& refined) {
  if (fairness == Fairness::None) return Check::Fair;
  std::unordered_map<std::uint32_t, std::size_t> enabled_in;  // class -> states of C enabling it
  std::unordered_set<std::uint32_t> taken;
  for (VertexId u : members) {
    for (std::uint32_t c : enabled_classes(g, u)) ++enabled_in[c];
    for (const auto& e : boost::make_iterator_range(boost::out_edges(u, g.graph))) {
      if (comp[boost::target(e, g.graph)] == comp[u]) taken.insert(g.graph[e].fairness);
    }
  }
  if (fairness == Fairness::Weak) {
    for (const auto& [c, n] : enabled_in) {
      if (n == members.size() && !taken.count(c)) return Check::Unfair;
    }
    return Check::Fair;
  }
  std::unordered_set<std::uint32_t> starved;
  for (const auto& [c, n] : enabled_in) if (!taken.count(c)) starved.insert(c);
  if (starved.empty()) return Check::Fair;
  refined.clear();
  for (VertexId u : members) {
    const auto cls = enabled_classes(g, u);
    if (std::none_of(cls.begin(), cls.end(), [&](std::uint32_t c) { return starved.count(c) != 0; })) refined.push_back(u);
  }
  return refined.empty() ? Check::Unfair : Check::Refine;
}

/// All fair sets inside `live` (vertex mask).
std::vector<FairSet> fair_sets(const ExploredGraph& g, const std::vector<std::uint8_t>& live, Fairness fairness) {
  std::vector<FairSet> out;
  std::vector<VertexId> comp;
  const std::vector<std::uint8_t> no_cut;
  std::vector<std::vector<VertexId>> work = components(g, live, no_cut, comp);
  std::vector<VertexId> comp_of = comp;  // for the first pass, all components at once
  std::vector<std::uint8_t> keep(g.size(), 0);
  std::vector<VertexId> refined;
  std::vector<std::vector<VertexId>> pending;
  while (true) {
    for (auto& members : work) {
      if (!has_internal_edge(g, members, comp_of, no_cut)) continue;
      switch (check_component(g, members, comp_of, fairness, refined)) {
        case Check::Fair: out.push_back({std::move(members)}); break;
        case Check::Unfair: break;
        case Check::Refine: pending.push_back(refined); break;
      }
    }
    if (pending.empty()) break;
    // Strong fairness: recompute the components of one refined set at a time.
    std::vector<VertexId> set = std::move(pending.back());
    pending.pop_back();
    for (VertexId v : set) keep[v] = 1;
    work = components(g, keep, no_cut, comp_of);
    for (VertexId v : set) keep[v] = 0;
  }
  return out;
}

/// Shortest path inside `inside` from `from` to a vertex satisfying `done`
/// (`from` itself counts only when allow_empty); appends the vertices after
/// `from`, the labels and the labels' fairness classes.
template <class Done>
bool walk_to(const ExploredGraph& g, const std::vector<std::uint8_t>& inside, VertexId from, bool allow_empty, Done done,
             std::vector<VertexId>& path, std::vector<std::uint64_t>& labels, std::vector<std::uint32_t>& classes) {
  if (allow_empty && done(from)) return true;
  struct Prev { VertexId u; std::uint64_t label; std::uint32_t cls; };
  std::unordered_map<VertexId, Prev> prev;
  std::deque<VertexId> queue{from};
  VertexId found = kNoVertex;
  while (!queue.empty() && found == kNoVertex) {
    const VertexId u = queue.front();
    queue.pop_front();
    for (const auto& e : boost::make_iterator_range(boost::out_edges(u, g.graph))) {
      const VertexId w = boost::target(e, g.graph);
      if (!inside[w] || prev.count(w)) continue;
      prev[w] = {u, g.graph[e].label, g.graph[e].fairness};
      if (done(w)) { found = w; break; }
      queue.push_back(w);
    }
  }
  if (found == kNoVertex) return false;
  std::vector<VertexId> rev;
  std::vector<Prev> steps;
  for (VertexId w = found;;) {
    const Prev p = prev.at(w);
    rev.push_back(w);
    steps.push_back(p);
    if (p.u == from) break;
    w = p.u;
  }
  path.insert(path.end(), rev.rbegin(), rev.rend());
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
    labels.push_back(it->label);
    classes.push_back(it->cls);
  }
  return true;
}

/// A fair cycle through `entry` inside the fair set: visits, for every class
/// the fairness asks for, a step of that class (or, for weak fairness, a
/// state where it is disabled), then returns to `entry`. Greedy, so not the
/// shortest fair cycle, but short.
void fair_cycle(const ExploredGraph& g, const FairSet& set, VertexId entry, Fairness fairness,
                std::vector<VertexId>& path, std::vector<std::uint64_t>& labels) {
  std::vector<std::uint8_t> inside(g.size(), 0);
  for (VertexId v : set.members) inside[v] = 1;
  std::unordered_set<std::uint32_t> owed;  // classes not yet served
  if (fairness != Fairness::None) {
    for (VertexId v : set.members) for (std::uint32_t c : enabled_classes(g, v)) owed.insert(c);
  }
  auto serve_state = [&](VertexId v) {
    if (fairness != Fairness::Weak) return;
    const auto cls = enabled_classes(g, v);
    for (auto it = owed.begin(); it != owed.end();) {
      it = std::binary_search(cls.begin(), cls.end(), *it) ? std::next(it) : owed.erase(it);
    }
  };
  std::vector<std::uint32_t> classes;
  const std::size_t cycle_start = path.size();  // path may already hold the prefix
  path.push_back(entry);
  serve_state(entry);
  VertexId cur = entry;
  auto useful = [&](VertexId v) {
    if (fairness == Fairness::Weak) {
      const auto cls = enabled_classes(g, v);
      for (std::uint32_t c : owed) if (!std::binary_search(cls.begin(), cls.end(), c)) return true;
    }
    for (const auto& e : boost::make_iterator_range(boost::out_edges(v, g.graph))) {
      if (inside[boost::target(e, g.graph)] && owed.count(g.graph[e].fairness)) return true;
    }
    return false;
  };
  while (!owed.empty()) {
    const std::size_t first_vertex = path.size();
    const std::size_t first_step = classes.size();
    if (!walk_to(g, inside, cur, true, useful, path, labels, classes)) {
      throw std::logic_error("fair cycle: an owed class cannot be served");
    }
    for (std::size_t i = first_vertex; i < path.size(); ++i) serve_state(path[i]);
    for (std::size_t i = first_step; i < classes.size(); ++i) owed.erase(classes[i]);
    cur = path.back();
    for (const auto& e : boost::make_iterator_range(boost::out_edges(cur, g.graph))) {
      const VertexId w = boost::target(e, g.graph);
      if (inside[w] && owed.count(g.graph[e].fairness)) {
        path.push_back(w);
        labels.push_back(g.graph[e].label);
        classes.push_back(g.graph[e].fairness);
        owed.erase(g.graph[e].fairness);
        serve_state(w);
        cur = w;
        break;
      }
    }
  }
  // Back to the entry, with at least one step.
  if (!(path.size() > cycle_start + 1 && cur == entry)) {
    if (!walk_to(g, inside, cur, false, [&](VertexId v) { return v == entry; }, path, labels, classes)) {
      throw std::logic_error("fair cycle: the set is not strongly connected");
    }
  }
}

}  // namespace

std::vector<std::uint8_t> before_goal(const ExploredGraph& g) {
  std::vector<std::uint8_t> live(g.size(), 0);
  if (g.size() == 0 || g.goal[0]) return live;
  std::deque<VertexId> queue{0};
  live[0] = 1;
  while (!queue.empty()) {
    const VertexId u = queue.front();
    queue.pop_front();
    for (const auto& e : boost::make_iterator_range(boost::out_edges(u, g.graph))) {
      const VertexId w = boost::target(e, g.graph);
      if (live[w] || g.goal[w]) continue;
      live[w] = 1;
      queue.push_back(w);
    }
  }
  return live;
}

FairRunResult find_unfinished_fair_run(const ExploredGraph& g, Fairness fairness, bool want_trace) {
  FairRunResult r;
  const std::vector<std::uint8_t> live = before_goal(g);
  // Where an unfinished run can stay: a fair set, or a state with no step at all.
  const std::vector<FairSet> sets = fair_sets(g, live, fairness);
  std::vector<VertexId> set_of(g.size(), kNoVertex);
  for (std::size_t i = 0; i < sets.size(); ++i) for (VertexId v : sets[i].members) set_of[v] = static_cast<VertexId>(i);
  auto target = [&](VertexId v) { return set_of[v] != kNoVertex || boost::out_degree(v, g.graph) == 0; };
  bool any = false;
  for (VertexId v = 0; v < g.size() && !any; ++v) any = live[v] && target(v);
  if (!any) return r;
  r.violated = true;
  // The nearest such state from the initial one, through states before the goal.
  std::vector<VertexId> path;
  std::vector<std::uint64_t> labels;
  std::vector<std::uint32_t> classes;
  if (!walk_to(g, live, 0, true, target, path, labels, classes)) throw std::logic_error("eventually-assembled: target not reachable");
  path.insert(path.begin(), 0);
  const VertexId entry = path.back();
  if (set_of[entry] == kNoVertex) {
    r.reason = kStopsShort;
    if (want_trace) r.trace = make_counterexample(g, path, labels);
    return r;
  }
  const std::size_t loop_start = path.size() - 1;
  path.pop_back();
  fair_cycle(g, sets[set_of[entry]], entry, fairness, path, labels);
  const std::size_t cycle = labels.size() - loop_start;
  r.reason = lasso_sentence(loop_start, cycle, fairness);
  if (want_trace) {
    r.trace = make_counterexample(g, path, labels);
    r.trace->loop_start = loop_start;
  }
  return r;
}

}  // namespace morphcheck::checker::detail

namespace morphcheck::checker {

std::string lasso_sentence(std::size_t loop_start, std::size_t cycle, Fairness fairness) {
  return fmt::format("from step {} a cycle of {} step{} repeats for ever without finishing the shape{}", loop_start, cycle,
                     cycle == 1 ? "" : "s",
                     fairness == Fairness::None ? ""
                     : fairness == Fairness::Weak ? ", and every step class enabled all along it is taken on it (weakly fair)"
                                                  : ", and every step class enabled on it is taken on it (strongly fair)");
}

}  // namespace morphcheck::checker
