#pragma once
// What a search found: a verdict per property, counterexamples, statistics.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "morphcheck/checker/transition_system.hpp"

namespace morphcheck::checker {

/// Bounded: a depth-bounded search (the Z3 engine's BMC) found no violation
/// up to PropertyOutcome::depth; never a pass.
enum class Verdict { Holds, Violated, Incomplete, Bounded };
std::string_view to_string(Verdict v);

/// A path from the initial state: states[0] is initial and labels[i] leads
/// from states[i] to states[i + 1]. For a step property the last label is
/// the violating step.
struct Counterexample {
  std::vector<std::vector<std::uint64_t>> states;
  std::vector<std::uint64_t> labels;
  bool ends_with_violating_step = false;
  /// A lasso (liveness): states[*loop_start..] is the cycle that repeats for
  /// ever. The last label returns to states[*loop_start], and states.back()
  /// repeats that state, so labels[i] still leads from states[i] to
  /// states[i + 1] for every i. nullopt: a finite path.
  std::optional<std::size_t> loop_start;
  std::size_t length() const { return labels.size(); }
};

struct PropertyOutcome {
  int property = 0;                       // bit index in PropertyMask
  Verdict verdict = Verdict::Incomplete;
  std::optional<Counterexample> trace;    // with Violated, when traces were wanted
  std::uint32_t depth = 0;                // with Violated: BFS depth of the violation; with Bounded: the depth searched
};

struct Stats {
  std::uint64_t states = 0;
  std::uint64_t transitions = 0;
  std::uint32_t depth = 0;           // deepest BFS level expanded
  double seconds = 0;
  double bytes_per_state = 0;        // visited set bytes / stored states
  std::size_t peak_memory_bytes = 0; // visited set plus queues, at the largest
  int threads = 1;
  int state_words = 1;
  /// The visited set (state_store.hpp) at the end of a search that stored
  /// states: the bits its key keeps of a short state (0: hashed), and how
  /// many of its shards were in the compact layout.
  struct Store {
    int key_bits = 0;
    int compact_shards = 0;
    int shards = 0;
  };
  std::optional<Store> store;
  bool reduction = false;                // partial-order reduction was on
  std::uint64_t reduced_expansions = 0;  // states expanded with an ample set only
  std::uint64_t full_expansions = 0;     // states expanded with every successor
};

struct CheckResult {
  std::vector<PropertyOutcome> outcomes;  // one per requested property, in bit order
  Stats stats;
  std::string incomplete_reason;          // set when a limit stopped the search
  bool exhausted = false;                 // the whole reachable space was explored
};

}  // namespace morphcheck::checker
