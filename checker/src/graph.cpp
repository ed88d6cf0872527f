#include "graph.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <utility>

#include "morphcheck/checker/state_store.hpp"
#include "collect_successors.hpp"

namespace morphcheck::checker::detail {

namespace {

using Clock = std::chrono::steady_clock;

/// Open addressing over dense ids: the states themselves live once, in
/// ExploredGraph::states, and a slot holds id + 1 (0 = empty), so the table
/// costs 4 bytes a slot whatever the state size.
class IdTable {
 public:
  IdTable(const std::vector<std::uint64_t>& states, int words) : states_(states), words_(words) { slots_.assign(1024, 0); }

  /// The id of `state`, or the new id `next` after inserting it.
  std::pair<VertexId, bool> insert(const std::uint64_t* state, VertexId next) {
    if ((count_ + 1) * 4 > slots_.size() * 3) grow();
    const std::uint64_t h = StateStore::hash(state, words_);
    std::size_t i = h & (slots_.size() - 1);
    while (slots_[i] != 0) {
      const VertexId id = slots_[i] - 1;
      if (std::equal(state, state + words_, &states_[static_cast<std::size_t>(id) * static_cast<std::size_t>(words_)])) {
        return {id, false};
      }
      i = (i + 1) & (slots_.size() - 1);
    }
    slots_[i] = next + 1;
    ++count_;
    return {next, true};
  }
  std::size_t bytes() const { return slots_.capacity() * sizeof(std::uint32_t); }

 private:
  void grow() {
    std::vector<std::uint32_t> old(slots_.size() * 2, 0);
    old.swap(slots_);
    for (std::uint32_t s : old) {
      if (s == 0) continue;
      const std::uint64_t h = StateStore::hash(&states_[static_cast<std::size_t>(s - 1) * static_cast<std::size_t>(words_)], words_);
      std::size_t i = h & (slots_.size() - 1);
      while (slots_[i] != 0) i = (i + 1) & (slots_.size() - 1);
      slots_[i] = s;
    }
  }

  const std::vector<std::uint64_t>& states_;
  int words_;
  std::vector<std::uint32_t> slots_;
  std::size_t count_ = 0;
};


template <class T>
std::size_t vector_bytes(const std::vector<T>& v) { return v.capacity() * sizeof(T); }

}  // namespace

std::size_t ExploredGraph::bytes() const {
  // The CSR graph: row starts, targets and edge properties.
  const std::size_t n = size();
  const std::size_t m = boost::num_edges(graph);
  const std::size_t csr = (n + 1) * sizeof(VertexId) + m * (sizeof(VertexId) + sizeof(EdgeInfo));
  return csr + vector_bytes(states) + vector_bytes(parent) + vector_bytes(parent_label) + vector_bytes(goal);
}

ExploredGraph explore_graph(const TransitionSystem& system, const CheckDef& def) {
  const auto start = Clock::now();
  ExploredGraph g;
  g.words = system.words();
  const auto uw = static_cast<std::size_t>(g.words);
  std::vector<std::uint64_t> init(uw);
  system.initial_state(init.data());

  IdTable table(g.states, g.words);
  g.states = init;
  table.insert(init.data(), 0);
  g.parent.push_back(kNoVertex);
  g.parent_label.push_back(0);

  std::vector<std::pair<VertexId, VertexId>> edges;
  std::vector<EdgeInfo> infos;
  auto expander = system.make_expander();
  detail::CollectSuccessors succ(g.words);
  std::string stopped;
  auto edge_bytes = [&] { return vector_bytes(edges) + vector_bytes(infos); };
  // States are expanded in id order, which is breadth-first order, so the
  // edges come out sorted by source, as the CSR constructor wants.
  for (std::size_t v = 0; v < g.parent.size(); ++v) {
    if ((v & 1023) == 0 && v > 0) {
      const std::size_t used = vector_bytes(g.states) + table.bytes() + edge_bytes() + g.parent.size() * 13;
      if (def.max_memory_bytes && used > def.max_memory_bytes) { stopped = "memory limit reached"; break; }
      if (def.time_limit_seconds > 0 &&
          std::chrono::duration<double>(Clock::now() - start).count() > def.time_limit_seconds) {
        stopped = "time limit reached";
        break;
      }
    }
    succ.states.clear();
    succ.labels.clear();
    // Copy the state: inserting successors may move g.states.
    std::copy_n(&g.states[v * uw], uw, init.begin());
    try {
      expander->expand(init.data(), succ, 0);
    } catch (const std::exception& e) {
      // As in the breadth-first engine: a state the model cannot expand
      // (a model limitation) stops the exploration, and nothing is decided.
      stopped = e.what();
      break;
    }
    for (std::size_t j = 0; j < succ.labels.size(); ++j) {
      const std::uint64_t* s = &succ.states[j * uw];
      const auto next = static_cast<VertexId>(g.parent.size());
      if (g.parent.size() >= kNoVertex - 1 || edges.size() >= std::numeric_limits<std::uint32_t>::max() - 1) {
        stopped = "the graph passed 2^32 states or edges";
        break;
      }
      g.states.insert(g.states.end(), s, s + uw);  // tentatively: the table compares against it
      const auto [id, fresh] = table.insert(s, next);
      if (fresh) {
        g.parent.push_back(static_cast<VertexId>(v));
        g.parent_label.push_back(succ.labels[j]);
      } else {
        g.states.resize(g.states.size() - uw);
      }
      edges.emplace_back(static_cast<VertexId>(v), id);
      infos.push_back({succ.labels[j], system.fairness_class(succ.labels[j]),
                       static_cast<std::uint8_t>(system.round_weight(init.data(), succ.labels[j], s) ? 1 : 0)});
    }
    if (!stopped.empty()) break;
    if (def.max_states && g.parent.size() > def.max_states) { stopped = "state limit reached"; break; }
  }
  g.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (!stopped.empty()) {
    g.incomplete_reason = stopped;
    g.complete = false;
    return g;
  }
  g.goal.resize(g.parent.size());
  for (std::size_t v = 0; v < g.goal.size(); ++v) g.goal[v] = system.is_goal(g.state(static_cast<VertexId>(v))) ? 1 : 0;
  g.graph = CsrGraph(boost::edges_are_sorted, edges.begin(), edges.end(), infos.begin(), static_cast<VertexId>(g.parent.size()));
  g.complete = true;
  g.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return g;
}

void tree_path(const ExploredGraph& g, VertexId v, std::vector<VertexId>& path, std::vector<std::uint64_t>& labels) {
  path.clear();
  labels.clear();
  for (VertexId u = v; u != kNoVertex; u = g.parent[u]) {
    path.push_back(u);
    if (g.parent[u] != kNoVertex) labels.push_back(g.parent_label[u]);
  }
  std::reverse(path.begin(), path.end());
  std::reverse(labels.begin(), labels.end());
}

Counterexample make_counterexample(const ExploredGraph& g, const std::vector<VertexId>& path,
                                   const std::vector<std::uint64_t>& labels) {
  if (path.size() != labels.size() + 1) throw std::logic_error("counterexample: states and labels do not fit");
  Counterexample cx;
  const auto uw = static_cast<std::size_t>(g.words);
  for (VertexId v : path) cx.states.emplace_back(g.state(v), g.state(v) + uw);
  cx.labels = labels;
  return cx;
}

}  // namespace morphcheck::checker::detail
