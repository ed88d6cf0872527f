#pragma once
// The explored graph the liveness engine works on: every reachable state
// once, numbered in breadth-first order from the initial state (so id 0 is
// initial and lower ids are never farther from it), and every transition as
// an edge of a Boost.Graph compressed sparse row graph carrying its label,
// its fairness class and its docking-round weight.

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/range/iterator_range.hpp>

#include <sys/mman.h>

#include <array>
#include <cstdlib>
#include <new>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "morphcheck/checker/check_def.hpp"
#include "morphcheck/checker/result.hpp"
#include "morphcheck/checker/transition_system.hpp"

namespace morphcheck::checker::detail {

/// Tables of 2 MiB and more are aligned to 2 MiB and offered to the kernel
/// for transparent huge pages (madvise): the id table is probed at random,
/// and on this virtual machine a probe's TLB miss costs more than its cache
/// miss (measured with bench/sweep_bench.sh).
template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHuge = std::size_t{2} << 20;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHuge) return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
    void* p = std::aligned_alloc(kHuge, rounded);
    if (p == nullptr) throw std::bad_alloc();
    ::madvise(p, rounded, MADV_HUGEPAGE);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < kHuge) {
      ::operator delete(p);
    } else {
      std::free(p);
    }
  }
  friend bool operator==(const HugePageAllocator&, const HugePageAllocator&) { return true; }
};

/// A vector of T whose large buffers ask for huge pages.
template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

struct EdgeInfo {
  std::uint64_t label = 0;
  std::uint32_t fairness = 0;   // TransitionSystem::fairness_class(label)
  std::uint8_t round = 0;       // TransitionSystem::round_weight
};

// 32-bit vertex and edge indices: half the bytes of the default, and a sweep
// never comes near four billion states.
using CsrGraph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, EdgeInfo,
                                                    boost::no_property, std::uint32_t, std::uint32_t>;
using VertexId = std::uint32_t;
inline constexpr VertexId kNoVertex = ~VertexId{0};

/// What the exploration keeps of each edge. always-assemblable needs only
/// the targets: `lean` keeps them in two plain arrays (row starts and
/// targets, 4 bytes an edge) and asks the system for neither the fairness
/// class nor the round of a step; the full form builds the Boost CSR graph
/// with an EdgeInfo per edge, for eventually-assembled and the metrics.
enum class EdgeForm : std::uint8_t { Full, Lean };

/// Safety on the same exploration (one pass for a sweep's safety and
/// liveness, docs/checker.md "Sweeps"): the first state, in breadth-first
/// id order, that violates each property, or the first violating step out
/// of it; a state's own violations come before those of its steps, as in
/// the breadth-first engine.
struct SafetyWatch {
  PropertyMask wanted = 0;        // the properties to decide
  PropertyMask deadlock = 0;      // the bit that stands for no-deadlock (within wanted), or 0
  struct Hit {
    std::uint32_t state = 0;      // VertexId of the violating state (or the step's source)
    std::optional<std::uint64_t> label;          // a step property: the violating step
    std::vector<std::uint64_t> successor;        // ... and the state it leads to
  };
  std::array<std::optional<Hit>, 32> first;     // by property bit
  PropertyMask violated = 0;

  // Early decisions (docs/checker.md, "Sweeps"), only for a lean graph
  // whose always-assemblable needs no trace. A reachable state with no
  // successor that is not a goal refutes AG EF goal by itself.
  bool refute_by_dead_end = false;  // look for such a state; once found, keep no more edges
  bool stop_when_decided = false;   // ... and stop at the end of the breadth-first level in
                                    // which the last property asked got its verdict
  std::optional<std::uint32_t> dead_end;  // VertexId of the first such state
};

struct ExploredGraph {
  int words = 1;
  EdgeForm form = EdgeForm::Full;
  std::uint64_t transitions = 0;           // edges generated (with duplicates), as the BFS counts them
  std::vector<std::uint64_t> states;       // id * words .. : the state's words
  std::vector<VertexId> parent;            // breadth-first tree: kNoVertex for the initial state
  std::vector<std::uint64_t> parent_label; // the label of the tree edge into the state
  std::vector<std::uint8_t> goal;          // TransitionSystem::is_goal
  CsrGraph graph;                          // EdgeForm::Full
  std::vector<std::uint32_t> row;          // EdgeForm::Lean: out-edges of v are targets[row[v] .. row[v + 1])
  std::vector<VertexId> targets;
  bool complete = false;                   // every reachable state was expanded
  bool edges_dropped = false;              // SafetyWatch::refute_by_dead_end: no edges kept (always-assemblable refuted)
  bool stopped_when_decided = false;       // SafetyWatch::stop_when_decided stopped it: complete stays false,
                                           // every property asked is violated
  std::string incomplete_reason;
  double seconds = 0;

  std::size_t size() const { return goal.size(); }
  const std::uint64_t* state(VertexId v) const { return &states[static_cast<std::size_t>(v) * static_cast<std::size_t>(words)]; }
  std::size_t bytes() const;
  std::size_t edge_count() const { return form == EdgeForm::Full ? boost::num_edges(graph) : targets.size(); }
  /// f(source, target) for every edge, in either form.
  template <class F>
  void for_each_edge(F&& f) const {
    if (form == EdgeForm::Full) {
      for (const auto& e : boost::make_iterator_range(boost::edges(graph))) f(boost::source(e, graph), boost::target(e, graph));
      return;
    }
    for (VertexId v = 0; v + 1 < row.size(); ++v) {
      for (std::uint32_t i = row[v]; i < row[v + 1]; ++i) f(v, targets[i]);
    }
  }
};

/// The per-state and per-edge arrays of an exploration, handed from one
/// search to the next (check_safety_and_liveness keeps one set per thread):
/// a sweep runs thousands of searches, and growing these arrays afresh each
/// time cost a copy on every doubling and a page fault on every new page
/// (measured with bench/sweep_bench.sh). Only their capacity is
/// reused, never their contents.
struct GraphBuffers {
  std::vector<std::uint64_t> states;
  std::vector<VertexId> parent;
  std::vector<std::uint64_t> parent_label;
  std::vector<std::uint32_t> row;
  std::vector<VertexId> targets;
  void take_from(ExploredGraph& g);
};

/// Breadth-first exploration of everything reachable, single-threaded,
/// within def's state, memory and time limits (a limit leaves complete false
/// and no edges; the states and the tree found so far stay, for the traces
/// of safety violations met before the stop). With `safety`, decides the
/// safety properties on the way.
/// `reuse`: arrays to fill (emptied first; ignored under a memory limit,
/// which counts capacity).
ExploredGraph explore_graph(const TransitionSystem& system, const CheckDef& def, EdgeForm form = EdgeForm::Full,
                            SafetyWatch* safety = nullptr, GraphBuffers* reuse = nullptr);

/// A counterexample along `path` (vertex ids, consecutive ones joined by the
/// labels in `labels`).
Counterexample make_counterexample(const ExploredGraph& g, const std::vector<VertexId>& path,
                                   const std::vector<std::uint64_t>& labels);
/// The breadth-first tree path from the initial state to v.
void tree_path(const ExploredGraph& g, VertexId v, std::vector<VertexId>& path, std::vector<std::uint64_t>& labels);

}  // namespace morphcheck::checker::detail
