#pragma once
// How to run a search: limits, threads and progress, each with a visible
// default (the Box2D `Def` habit).

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>

#include "morphcheck/checker/state_store.hpp"
#include "morphcheck/checker/transition_system.hpp"

namespace morphcheck::checker {

/// A snapshot of a running search, for progress lines.
struct Progress {
  std::uint64_t states = 0;       // distinct states stored
  std::uint64_t transitions = 0;  // successors generated
  std::uint64_t queue = 0;        // states waiting to be expanded
  std::uint32_t depth = 0;        // BFS level being expanded
  double seconds = 0;
  std::size_t memory_bytes = 0;
};

class StateSymmetry;  // symmetry.hpp

struct CheckDef {
  PropertyMask properties = ~PropertyMask{0};  // which properties to decide
  std::uint64_t max_states = 0;                // 0: no limit; reaching it gives incomplete
  std::size_t max_memory_bytes = 0;            // 0: no limit; the process's resident memory, predicted
                                               // before each large allocation (docs/checker.md)
  double time_limit_seconds = 0;               // 0: no limit
  /// Set (e.g. by a signal handler) to stop the search like a limit:
  /// "interrupted". Read every chunk of states; may be null.
  const std::atomic<bool>* stop = nullptr;
  /// Another engine running beside this search (combined.hpp): the
  /// properties it has settled (read at every level: the search ends once
  /// every property is settled there or violated here, and it still checks
  /// the settled ones, so that a counterexample to one shows a
  /// disagreement), and where this search publishes its violations as it
  /// finds them. Either may be null.
  const std::atomic<PropertyMask>* settled_elsewhere = nullptr;
  std::atomic<PropertyMask>* violations_found = nullptr;
  int threads = 1;                             // 0: one per hardware thread
  bool want_traces = true;                     // reconstruct counterexamples
  /// Rebuild each counterexample at the end of the level where it was found
  /// when the search goes on past it, instead of at the end: the same
  /// traces, off the tail of a search that another engine ends (combined.hpp).
  bool traces_as_found = false;
  StoreKind store = StoreKind::automatic;      // the visited set's layout (state_store.hpp)
  std::size_t plain_store_bytes = 0;           // automatic: plain tables' bytes before the change to
                                               // compact; 0: 1 GiB, or a quarter of max_memory_bytes
  bool reduction = false;                      // partial-order reduction (Expander::expand_reduced): safety only
  const StateSymmetry* symmetry = nullptr;     // symmetry reduction (symmetry.hpp): search the quotient; safety only
  std::function<void(const Progress&)> on_progress;  // called about once a second, if set
  double progress_interval_seconds = 1.0;
};

inline CheckDef default_check_def() { return CheckDef{}; }

}  // namespace morphcheck::checker
