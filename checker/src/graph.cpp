#include "graph.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <utility>

#include "morphcheck/checker/state_store.hpp"

namespace morphcheck::checker::detail {

namespace {

using Clock = std::chrono::steady_clock;

/// Open addressing over dense ids: the states themselves live once, in
/// ExploredGraph::states. A slot holds id + 1 (0 = empty) in its low half
/// and the top 32 bits of the state's hash in its high half: a probe
/// compares the state's words only when the tags agree (almost always a
/// true duplicate), so it seldom touches the state array, and the table
/// grows without hashing the states again (the tag's top bits are the home
/// slot). Exact, like the visited set: the tag only skips comparisons.
class IdTable {
 public:
  IdTable(const std::vector<std::uint64_t>& states, int words) : states_(states), words_(words) { resize(10); }

  /// The id of `state`, or the new id `next` after inserting it.
  std::pair<VertexId, bool> insert(const std::uint64_t* state, VertexId next) {
    if ((count_ + 1) * 4 > slots_.size() * 3) grow();
    const auto tag = static_cast<std::uint32_t>(StateStore::hash(state, words_) >> 32);
    std::size_t i = home(tag);
    for (;;) {
      const std::uint64_t slot = slots_[i];
      if (slot == 0) break;
      if (static_cast<std::uint32_t>(slot >> 32) == tag) {
        const VertexId id = static_cast<VertexId>(slot) - 1;
        if (same(state, id)) return {id, false};
      }
      i = (i + 1) & mask_;
    }
    slots_[i] = (static_cast<std::uint64_t>(tag) << 32) | (static_cast<std::uint64_t>(next) + 1);
    ++count_;
    return {next, true};
  }
  std::size_t bytes() const { return slots_.capacity() * sizeof(std::uint64_t); }

 private:
  std::size_t home(std::uint32_t tag) const { return static_cast<std::size_t>(tag) >> (32 - bits_); }
  bool same(const std::uint64_t* state, VertexId id) const {
    const std::uint64_t* stored = &states_[static_cast<std::size_t>(id) * static_cast<std::size_t>(words_)];
    if (words_ == 1) return *stored == *state;
    return std::equal(state, state + words_, stored);
  }
  void resize(int bits) {
    bits_ = bits;
    slots_.assign(std::size_t{1} << bits, 0);
    mask_ = slots_.size() - 1;
  }
  void grow() {
    if (bits_ >= 32) throw std::length_error("the liveness graph's state table passed 2^32 slots");
    std::vector<std::uint64_t> old;
    old.swap(slots_);
    resize(bits_ + 1);
    for (std::uint64_t s : old) {
      if (s == 0) continue;
      std::size_t i = home(static_cast<std::uint32_t>(s >> 32));
      while (slots_[i] != 0) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }

  const std::vector<std::uint64_t>& states_;
  int words_;
  int bits_ = 0;
  std::vector<std::uint64_t> slots_;
  std::size_t mask_ = 0;
  std::size_t count_ = 0;
};

/// A state's successors, their labels and what each step violates.
struct Successors final : SuccessorVisitor {
  int words;
  std::vector<std::uint64_t> states;
  std::vector<std::uint64_t> labels;
  std::vector<PropertyMask> step_violations;
  explicit Successors(int w) : words(w) {}
  void operator()(const std::uint64_t* s, std::uint64_t label, PropertyMask violations) override {
    states.insert(states.end(), s, s + words);
    labels.push_back(label);
    step_violations.push_back(violations);
  }
  void clear() { states.clear(); labels.clear(); step_violations.clear(); }
};

/// Records the first hit of each property in `mask` (the earliest in id
/// order wins because states are expanded in id order).
void note_hits(SafetyWatch& w, PropertyMask mask, VertexId v, const std::uint64_t* label, const std::uint64_t* successor,
               std::size_t words) {
  mask &= w.wanted & ~w.violated;
  while (mask) {
    const int p = std::countr_zero(mask);
    mask &= mask - 1;
    SafetyWatch::Hit h;
    h.state = v;
    if (label) {
      h.label = *label;
      h.successor.assign(successor, successor + words);
    }
    w.first[static_cast<std::size_t>(p)] = std::move(h);
    w.violated |= PropertyMask{1} << p;
  }
}

template <class T>
std::size_t vector_bytes(const std::vector<T>& v) { return v.capacity() * sizeof(T); }

}  // namespace

std::size_t ExploredGraph::bytes() const {
  // The CSR graph: row starts, targets and edge properties; or the lean arrays.
  const std::size_t n = size();
  const std::size_t m = edge_count();
  const std::size_t edges = form == EdgeForm::Full ? (n + 1) * sizeof(VertexId) + m * (sizeof(VertexId) + sizeof(EdgeInfo))
                                                   : vector_bytes(row) + vector_bytes(targets);
  return edges + vector_bytes(states) + vector_bytes(parent) + vector_bytes(parent_label) + vector_bytes(goal);
}

ExploredGraph explore_graph(const TransitionSystem& system, const CheckDef& def, EdgeForm form, SafetyWatch* safety) {
  const auto start = Clock::now();
  ExploredGraph g;
  g.words = system.words();
  g.form = form;
  const bool full = form == EdgeForm::Full;
  const auto uw = static_cast<std::size_t>(g.words);
  std::vector<std::uint64_t> init(uw);
  system.initial_state(init.data());

  IdTable table(g.states, g.words);
  g.states = init;
  table.insert(init.data(), 0);
  g.parent.push_back(kNoVertex);
  g.parent_label.push_back(0);

  std::vector<std::pair<VertexId, VertexId>> edges;  // Full: sorted by source, for the CSR constructor
  std::vector<EdgeInfo> infos;
  if (!full) g.row.push_back(0);
  auto expander = system.make_expander();
  Successors succ(g.words);
  std::string stopped;
  auto edge_bytes = [&] { return vector_bytes(edges) + vector_bytes(infos) + vector_bytes(g.row) + vector_bytes(g.targets); };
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
      if (def.stop != nullptr && def.stop->load(std::memory_order_relaxed)) { stopped = "interrupted"; break; }
    }
    succ.clear();
    // Copy the state: inserting successors may move g.states.
    std::copy_n(&g.states[v * uw], uw, init.begin());
    const PropertyMask undecided = safety ? safety->wanted & ~safety->violated : 0;
    Expansion e;
    try {
      e = expander->expand(init.data(), succ, undecided);
    } catch (const std::exception& ex) {
      // As in the breadth-first engine: a state the model cannot expand
      // (a model limitation) stops the exploration, and nothing is decided.
      stopped = ex.what();
      break;
    }
    if (safety && undecided) {
      PropertyMask bad = e.state_violations;
      if (succ.labels.empty() && !e.final) bad |= safety->deadlock;
      note_hits(*safety, bad, static_cast<VertexId>(v), nullptr, nullptr, uw);
      for (std::size_t j = 0; j < succ.labels.size(); ++j) {
        if (succ.step_violations[j] & safety->wanted & ~safety->violated) {
          note_hits(*safety, succ.step_violations[j], static_cast<VertexId>(v), &succ.labels[j], &succ.states[j * uw], uw);
        }
      }
    }
    g.transitions += succ.labels.size();
    for (std::size_t j = 0; j < succ.labels.size(); ++j) {
      const std::uint64_t* s = &succ.states[j * uw];
      const auto next = static_cast<VertexId>(g.parent.size());
      if (g.parent.size() >= kNoVertex - 1 || edges.size() + g.targets.size() >= std::numeric_limits<std::uint32_t>::max() - 1) {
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
      if (full) {
        edges.emplace_back(static_cast<VertexId>(v), id);
        infos.push_back({succ.labels[j], system.fairness_class(succ.labels[j]),
                         static_cast<std::uint8_t>(system.round_weight(init.data(), succ.labels[j], s) ? 1 : 0)});
      } else {
        g.targets.push_back(id);
      }
    }
    if (!full) g.row.push_back(static_cast<std::uint32_t>(g.targets.size()));
    if (!stopped.empty()) break;
    if (def.max_states && g.parent.size() > def.max_states) { stopped = "state limit reached"; break; }
  }
  g.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (!stopped.empty()) {
    g.incomplete_reason = stopped;
    g.complete = false;
    g.row.clear();
    g.targets.clear();
    return g;
  }
  g.goal.resize(g.parent.size());
  for (std::size_t v = 0; v < g.goal.size(); ++v) g.goal[v] = system.is_goal(g.state(static_cast<VertexId>(v))) ? 1 : 0;
  if (full) {
    g.graph = CsrGraph(boost::edges_are_sorted, edges.begin(), edges.end(), infos.begin(), static_cast<VertexId>(g.parent.size()));
  }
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
