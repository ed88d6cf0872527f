#include "graph.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <utility>

#include "graph_memory.hpp"

namespace morphcheck::checker::detail {

namespace {

using Clock = std::chrono::steady_clock;

/// The slots of the table a hash table of `slots` grows to, at load 3/4,
/// to hold `count` entries, in bytes; 0 when it need not grow.
inline std::size_t table_growth_bytes(std::size_t count, std::size_t slots, std::size_t slot_bytes) {
  if (count * 4 <= slots * 3) return 0;
  while (count * 4 > slots * 3) slots *= 2;
  return slots * slot_bytes;
}

/// Open addressing over dense ids: the states themselves live once, in
/// ExploredGraph::states. A slot holds the state's first word, and id + 1
/// (0 = empty) with the top 32 bits of the state's hash: a probe compares
/// the first word and the tag in the slot itself, and reads the state array
/// only for the other words of a longer state, so a one-word state costs one
/// cache miss (the slot), which a batch of successors can overlap
/// (prefetch). The table grows without hashing the states again: the tag's
/// top bits are the home slot. Exact, like the visited set.
class IdTable {
  /// A bijective 64-bit finaliser (two multiply-xorshift rounds): every bit
  /// of the input moves the top bits, which pick the slot.
  static std::uint64_t mix(std::uint64_t x) {
    x ^= x >> 32;
    x *= 0xd6e8feb86659fd93ULL;
    x ^= x >> 32;
    x *= 0xd6e8feb86659fd93ULL;
    x ^= x >> 32;
    return x;
  }

 public:
  IdTable(const std::vector<std::uint64_t>& states, int words) : states_(states), words_(words) { resize(10); }

  /// The top 32 bits of a 64-bit hash of the state. The table's own hash,
  /// inlined: a call into the hashing library per successor cost more than
  /// the mixing (measured with bench/sweep_bench.sh). Ids do not
  /// depend on it (they are breadth-first order), only the slots do.
  static std::uint32_t tag_of(const std::uint64_t* state, int words) {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(words);
    for (int w = 0; w < words; ++w) h = mix(h ^ state[w]);
    return static_cast<std::uint32_t>(h >> 32);
  }
  void prefetch(std::uint32_t tag) const { __builtin_prefetch(&slots_[home(tag)]); }
  /// Room for `n` more states without growing (so that prefetched slots stay put).
  void reserve(std::size_t n) {
    while ((count_ + n) * 4 > slots_.size() * 3) grow();
  }
  /// The bytes of the new slots reserve(n) allocates beside the old ones (0: none).
  std::size_t growth_bytes(std::size_t n) const { return table_growth_bytes(count_ + n, slots_.size(), sizeof(Slot)); }

  /// The id of `state` (whose tag is `tag`), or the new id `next` after
  /// inserting it. Call reserve first.
  std::pair<VertexId, bool> insert(const std::uint64_t* state, std::uint32_t tag, VertexId next) {
    std::size_t i = home(tag);
    for (;;) {
      const Slot& slot = slots_[i];
      if (slot.tag_id == 0) break;
      if (slot.first == state[0] && static_cast<std::uint32_t>(slot.tag_id >> 32) == tag) {
        const VertexId id = static_cast<VertexId>(slot.tag_id) - 1;
        if (words_ == 1 || same_rest(state, id)) return {id, false};
      }
      i = (i + 1) & mask_;
    }
    slots_[i] = {state[0], (static_cast<std::uint64_t>(tag) << 32) | (static_cast<std::uint64_t>(next) + 1)};
    ++count_;
    return {next, true};
  }
  std::size_t bytes() const { return slots_.capacity() * sizeof(Slot); }
  std::size_t size() const { return count_; }
  /// Gives the slots back (the exploration moved on to a WordSet).
  void release() {
    std::vector<Slot, HugePageAllocator<Slot>> none;
    none.swap(slots_);
  }

 private:
  struct Slot {
    std::uint64_t first = 0;
    std::uint64_t tag_id = 0;
  };
  std::size_t home(std::uint32_t tag) const { return static_cast<std::size_t>(tag) >> (32 - bits_); }
  bool same_rest(const std::uint64_t* state, VertexId id) const {
    const std::uint64_t* stored = &states_[static_cast<std::size_t>(id) * static_cast<std::size_t>(words_)];
    return std::equal(state + 1, state + words_, stored + 1);
  }
  void resize(int bits) {
    bits_ = bits;
    slots_.assign(std::size_t{1} << bits, Slot{});
    mask_ = slots_.size() - 1;
  }
  void grow() {
    if (bits_ >= 32) throw std::length_error("the liveness graph's state table passed 2^32 slots");
    std::vector<Slot, HugePageAllocator<Slot>> old;
    old.swap(slots_);
    resize(bits_ + 1);
    for (const Slot& s : old) {
      if (s.tag_id == 0) continue;
      std::size_t i = home(static_cast<std::uint32_t>(s.tag_id >> 32));
      while (slots_[i].tag_id != 0) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }

  const std::vector<std::uint64_t>& states_;
  int words_;
  int bits_ = 0;
  std::vector<Slot, HugePageAllocator<Slot>> slots_;
  std::size_t mask_ = 0;
  std::size_t count_ = 0;
};

/// Appends a state's few words: push_back's inlined fast path, where a
/// range insert is an out-of-line call and a memmove per state (measured:
/// a tenth of a sweep's instructions, docs/performance.md).
inline void append_words(std::vector<std::uint64_t>& to, const std::uint64_t* s, std::size_t words) {
  for (std::size_t w = 0; w < words; ++w) to.push_back(s[w]);
}

/// Membership only, for one-word states, once no edge is kept any more
/// (SafetyWatch::refute_by_dead_end): a new state's id is the next one and
/// a known state's id is not needed, so a slot is the state word itself, 8
/// bytes where IdTable takes 16. The table is probed at random, once per
/// successor, and on this machine that probe's cache and TLB misses are
/// most of the exploration's own cost: half the bytes, fewer misses
/// (measured with bench/sweep_bench.sh). The home slot is the same
/// tag as IdTable's, so successors hashed for one serve the other.
class WordSet {
 public:
  WordSet() { resize(10); }
  void prefetch(std::uint32_t tag) const { __builtin_prefetch(&slots_[home(tag)]); }
  void reserve(std::size_t n) {
    while ((count_ + n) * 4 > slots_.size() * 3) grow();
  }
  std::size_t growth_bytes(std::size_t n) const { return table_growth_bytes(count_ + n, slots_.size(), sizeof(std::uint64_t)); }
  /// True when `word` was not in the set (and is now). Call reserve first.
  bool insert(std::uint64_t word, std::uint32_t tag) {
    if (word == 0) {  // 0 marks an empty slot: the zero state is kept aside
      if (has_zero_) return false;
      has_zero_ = true;
      ++count_;
      return true;
    }
    std::size_t i = home(tag);
    for (;;) {
      const std::uint64_t slot = slots_[i];
      if (slot == 0) break;
      if (slot == word) return false;
      i = (i + 1) & mask_;
    }
    slots_[i] = word;
    ++count_;
    return true;
  }
  std::size_t bytes() const { return slots_.capacity() * sizeof(std::uint64_t); }

 private:
  std::size_t home(std::uint32_t tag) const { return static_cast<std::size_t>(tag) >> (32 - bits_); }
  void resize(int bits) {
    bits_ = bits;
    slots_.assign(std::size_t{1} << bits, 0);
    mask_ = slots_.size() - 1;
  }
  void grow() {
    if (bits_ >= 32) throw std::length_error("the liveness graph's state set passed 2^32 slots");
    HugeVector<std::uint64_t> old;
    old.swap(slots_);
    resize(bits_ + 1);
    for (const std::uint64_t w : old) {
      if (w == 0) continue;
      std::size_t i = home(IdTable::tag_of(&w, 1));
      while (slots_[i] != 0) i = (i + 1) & mask_;
      slots_[i] = w;
    }
  }

  int bits_ = 0;
  HugeVector<std::uint64_t> slots_;
  std::size_t mask_ = 0;
  std::size_t count_ = 0;
  bool has_zero_ = false;
};

/// A state's successors, their labels and what each step violates.
/// The arrays only grow (a state has a few dozen successors at most), so
/// adding one is three stores, not three push_backs.
struct Successors final : SuccessorVisitor {
  std::size_t words;
  std::size_t count = 0;
  std::vector<std::uint64_t> states;       // count * words used
  std::vector<std::uint64_t> labels;       // count used
  std::vector<PropertyMask> step_violations;
  explicit Successors(int w) : words(static_cast<std::size_t>(w)) { grow(); }
  void operator()(const std::uint64_t* s, std::uint64_t label, PropertyMask violations) override {
    if (count == labels.size()) grow();
    std::uint64_t* to = states.data() + count * words;
    for (std::size_t w = 0; w < words; ++w) to[w] = s[w];
    labels[count] = label;
    step_violations[count] = violations;
    ++count;
  }
  std::size_t size() const { return count; }
  void clear() { count = 0; }

 private:
  [[gnu::noinline]] void grow() {  // rare: kept out of the hot path's registers
    const std::size_t capacity = std::max<std::size_t>(64, 2 * labels.size());
    states.resize(capacity * words);
    labels.resize(capacity);
    step_violations.resize(capacity);
  }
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

void GraphBuffers::take_from(ExploredGraph& g) {
  states = std::move(g.states);
  parent = std::move(g.parent);
  parent_label = std::move(g.parent_label);
  row = std::move(g.row);
  targets = std::move(g.targets);
}

ExploredGraph explore_graph(const TransitionSystem& system, const CheckDef& def, EdgeForm form, SafetyWatch* safety,
                            GraphBuffers* reuse) {
  const auto start = Clock::now();
  ExploredGraph g;
  if (reuse != nullptr && def.max_memory_bytes == 0) {
    g.states = std::move(reuse->states);
    g.parent = std::move(reuse->parent);
    g.parent_label = std::move(reuse->parent_label);
    g.row = std::move(reuse->row);
    g.targets = std::move(reuse->targets);
    g.states.clear();
    g.parent.clear();
    g.parent_label.clear();
    g.row.clear();
    g.targets.clear();
  }
  g.words = system.words();
  g.form = form;
  const bool full = form == EdgeForm::Full;
  const auto uw = static_cast<std::size_t>(g.words);
  std::vector<std::uint64_t> init(uw);
  system.initial_state(init.data());

  IdTable table(g.states, g.words);
  g.states.assign(init.begin(), init.end());
  table.reserve(1);
  table.insert(init.data(), IdTable::tag_of(init.data(), g.words), 0);
  g.parent.push_back(kNoVertex);
  g.parent_label.push_back(0);

  std::vector<std::pair<VertexId, VertexId>> edges;  // Full: sorted by source, for the CSR constructor
  std::vector<EdgeInfo> infos;
  if (!full) g.row.push_back(0);
  auto expander = system.make_expander();
  std::string stopped;
  auto edge_bytes = [&] { return vector_bytes(edges) + vector_bytes(infos) + vector_bytes(g.row) + vector_bytes(g.targets); };
  // States are expanded in id order, which is breadth-first order, so the
  // edges come out sorted by source, as the CSR constructor wants. One state
  // is in flight: its successors are hashed and their slots prefetched, and
  // they are inserted only after the next state is expanded, so the table's
  // cache (and TLB) misses overlap the model's work. Breadth-first order is
  // kept: the successors of v are inserted before those of v + 1.
  struct Batch {
    Successors succ;
    std::vector<std::uint32_t> tags;
    std::vector<std::uint64_t> source;
    VertexId v = 0;
    bool pending = false;
    explicit Batch(int w) : succ(w) {}
  };
  Batch first_batch(g.words), second_batch(g.words);
  Batch* ready = &first_batch;  // expanded, waiting to be inserted
  Batch* next = &second_batch;  // the one being expanded
  std::optional<WordSet> word_set;  // replaces the table once no edge is kept (one-word states)
  // The memory limit, kept ahead (graph_memory.hpp): what the process held
  // when the exploration started, what the graph holds, `growth` about to
  // be allocated, and what the complete graph will need after it.
  const std::size_t baseline = def.max_memory_bytes != 0 ? resident_bytes() : 0;
  auto over_memory_limit = [&](std::size_t growth) {
    if (def.max_memory_bytes == 0) return false;
    const std::size_t held = vector_bytes(g.states) + vector_bytes(g.parent) + vector_bytes(g.parent_label) + table.bytes() +
                             (word_set ? word_set->bytes() : 0) + edge_bytes();
    const std::size_t after = g.edges_dropped ? 0 : bytes_after_exploration(g.parent.size(), edges.size() + g.targets.size(),
                                                                            full, sizeof(EdgeInfo));
    return baseline + held + growth + after > def.max_memory_bytes;
  };
  auto insert_batch = [&](Batch& b) {
    b.pending = false;
    const std::size_t n = b.succ.size();
    const std::size_t growth = (word_set ? word_set->growth_bytes(n) : table.growth_bytes(n)) + growth_bytes(g.states, n * uw) +
                               growth_bytes(g.parent, n) + growth_bytes(g.parent_label, n) +
                               (g.edges_dropped ? 0 : full ? growth_bytes(edges, n) + growth_bytes(infos, n)
                                                           : growth_bytes(g.targets, n) + growth_bytes(g.row, 1));
    if (growth != 0 && over_memory_limit(growth)) {
      stopped = "memory limit reached";
      return false;
    }
    if (!word_set) table.reserve(n);
    // Checked once a batch (it may stop up to n states early), not once a successor.
    if (g.parent.size() + n >= kNoVertex - 1 || edges.size() + g.targets.size() + n >= std::numeric_limits<std::uint32_t>::max() - 1) {
      stopped = "the graph passed 2^32 states or edges";
      return false;
    }
    if (word_set) {
      // No edges any more, one-word states: membership is all that is asked.
      word_set->reserve(n);
      for (std::size_t j = 0; j < n; ++j) {
        const std::uint64_t s = b.succ.states[j];
        if (!word_set->insert(s, b.tags[j])) continue;
        g.states.push_back(s);
        g.parent.push_back(b.v);
        g.parent_label.push_back(b.succ.labels[j]);
      }
      return true;
    }
    for (std::size_t j = 0; j < n; ++j) {
      const std::uint64_t* s = &b.succ.states[j * uw];
      const auto fresh_id = static_cast<VertexId>(g.parent.size());
      // The table reads the stored words of known states only, so a new
      // state is stored once it is known to be new.
      const auto [id, fresh] = table.insert(s, b.tags[j], fresh_id);
      if (fresh) {
        append_words(g.states, s, uw);
        g.parent.push_back(b.v);
        g.parent_label.push_back(b.succ.labels[j]);
      }
      if (g.edges_dropped) {
        // always-assemblable is refuted: the search goes on for safety alone.
      } else if (full) {
        edges.emplace_back(b.v, id);
        infos.push_back({b.succ.labels[j], system.fairness_class(b.succ.labels[j]),
                         static_cast<std::uint8_t>(system.round_weight(b.source.data(), b.succ.labels[j], s) ? 1 : 0)});
      } else {
        g.targets.push_back(id);
      }
    }
    if (!full && !g.edges_dropped) g.row.push_back(static_cast<std::uint32_t>(g.targets.size()));
    return true;
  };
  const bool watch_dead_ends = safety != nullptr && safety->refute_by_dead_end && !full;
  const bool watch_levels = watch_dead_ends && safety->stop_when_decided;
  auto decided = [&] {
    return (safety->violated & safety->wanted) == safety->wanted && safety->dead_end.has_value();
  };
  std::size_t level_end = 1;  // watch_levels: the first id past the breadth-first level being expanded
  for (std::size_t v = 0;; ++v) {
    if (watch_levels && v == level_end) {
      // A level is expanded when its last state's successors are in.
      if (ready->pending && !insert_batch(*ready)) break;
      level_end = g.parent.size();
      if (v < g.parent.size() && decided()) {
        // Every state of the levels 0..d (d: where the last verdict came)
        // is expanded and every state of level d + 1 stored: the count
        // depends on the state space alone, not on the order within a
        // level (so mirror twins count alike).
        g.stopped_when_decided = true;
        break;
      }
    }
    if (v >= g.parent.size() && ready->pending && !insert_batch(*ready)) break;
    if (v >= g.parent.size()) break;  // every state expanded
    if ((v & 1023) == 0 && v > 0) {
      if (over_memory_limit(0)) { stopped = "memory limit reached"; break; }
      if (def.time_limit_seconds > 0 &&
          std::chrono::duration<double>(Clock::now() - start).count() > def.time_limit_seconds) {
        stopped = "time limit reached";
        break;
      }
      if (def.stop != nullptr && def.stop->load(std::memory_order_relaxed)) { stopped = "interrupted"; break; }
    }
    Batch& b = *next;
    b.succ.clear();
    // Copy the state: inserting successors may move g.states.
    b.source.assign(&g.states[v * uw], &g.states[v * uw] + uw);
    b.v = static_cast<VertexId>(v);
    const PropertyMask undecided = safety ? safety->wanted & ~safety->violated : 0;
    Expansion e;
    try {
      e = expander->expand(b.source.data(), b.succ, undecided);
    } catch (const std::exception& ex) {
      // As in the breadth-first engine: a state the model cannot expand
      // (a model limitation) stops the exploration, and nothing is decided.
      stopped = ex.what();
      break;
    }
    const std::size_t n = b.succ.size();
    if (safety && undecided) {
      PropertyMask bad = e.state_violations;
      if (n == 0 && !e.final) bad |= safety->deadlock;
      note_hits(*safety, bad, b.v, nullptr, nullptr, uw);
      for (std::size_t j = 0; j < n; ++j) {
        if (b.succ.step_violations[j] & safety->wanted & ~safety->violated) {
          note_hits(*safety, b.succ.step_violations[j], b.v, &b.succ.labels[j], &b.succ.states[j * uw], uw);
        }
      }
    }
    if (watch_dead_ends && n == 0 && !safety->dead_end && !system.is_goal(b.source.data())) {
      // No way on and not the finished shape: AG EF goal fails here, so
      // the edges (kept only for the backward search) are not needed.
      safety->dead_end = b.v;
      g.edges_dropped = true;
      g.row.clear();
      g.targets.clear();
      if (g.words == 1) {
        // Every state stored so far is in the table: move them to the set.
        word_set.emplace();
        word_set->reserve(table.size());
        for (const std::uint64_t s : g.states) word_set->insert(s, IdTable::tag_of(&s, 1));
        table.release();
      }
    }
    g.transitions += n;
    b.tags.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      b.tags[j] = IdTable::tag_of(&b.succ.states[j * uw], g.words);
      // A hint: a table that grows meanwhile only wastes it.
      if (word_set) {
        word_set->prefetch(b.tags[j]);
      } else {
        table.prefetch(b.tags[j]);
      }
    }
    b.pending = true;
    if (ready->pending && !insert_batch(*ready)) break;
    std::swap(ready, next);
    if (def.max_states && g.parent.size() > def.max_states) { stopped = "state limit reached"; break; }
  }
  g.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (g.stopped_when_decided) return g;
  if (!stopped.empty()) {
    g.incomplete_reason = stopped;
    g.complete = false;
    g.row.clear();
    g.targets.clear();
    return g;
  }
  g.complete = true;
  if (g.edges_dropped) {
    // Nothing left to decide on the graph: no goal marks, no edges.
    g.seconds = std::chrono::duration<double>(Clock::now() - start).count();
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
