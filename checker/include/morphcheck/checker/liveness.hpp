#pragma once
// The liveness engine: explores the whole reachable graph once, keeps it in a
// Boost.Graph compressed sparse row graph, and decides on its strongly
// connected components
//   always-assemblable    AG EF goal
//   eventually-assembled  every fair run reaches the goal (none, weak or strong fairness)
// and measures how fast the goal is reached (docking rounds, expected steps
// under a uniformly random scheduler). docs/checker.md, "Liveness".

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "morphcheck/checker/check_def.hpp"
#include "morphcheck/checker/result.hpp"
#include "morphcheck/checker/transition_system.hpp"

namespace morphcheck::checker {

enum class Fairness : std::uint8_t { None, Weak, Strong };
std::string_view to_string(Fairness f);
/// "none", "weak" or "strong"; nullopt otherwise.
std::optional<Fairness> parse_fairness(std::string_view word);

inline constexpr std::string_view kAlwaysAssemblable = "always-assemblable";
inline constexpr std::string_view kEventuallyAssembled = "eventually-assembled";

/// The sentences of a liveness counterexample (its trace's `violation`),
/// which `morphcheck trace` checks word for word.
inline constexpr std::string_view kNoLongerAssemblable =
    "from the last state of the trace the finished shape can no longer be reached";
inline constexpr std::string_view kStopsShort = "the run stops short of the finished shape: no step is enabled in its last state";
/// A lasso: steps loop_start .. loop_start + cycle - 1 repeat for ever.
std::string lasso_sentence(std::size_t loop_start, std::size_t cycle, Fairness fairness);

struct LivenessDef {
  bool always_assemblable = true;
  bool eventually_assembled = true;
  Fairness fairness = Fairness::Weak;
  bool metrics = true;           // docking rounds and expected steps to completion
  bool want_traces = true;
  /// check_safety_and_liveness, always-assemblable alone, no metrics, no
  /// traces: stop once every property asked is violated, at the end of
  /// that breadth-first level (docs/checker.md, "Sweeps").
  bool stop_when_decided = false;
  /// check_safety_and_liveness: keep the exploration's arrays (their
  /// capacity) for this thread's next search, as a sweep's job runs one
  /// search after the other. Ignored under a memory limit.
  bool reuse_buffers = false;
  /// check_safety_and_liveness, always-assemblable alone, no metrics: search
  /// the quotient by this automorphism (symmetry.hpp; a sweep's self-mirror
  /// shape under multiple entries), one state per orbit, and lift every
  /// trace back to a run of the system (docs/checker.md, "Sweeps"). The
  /// counts are then those of the quotient. Null: the whole state space.
  const StateSymmetry* symmetry = nullptr;
};

struct LivenessOutcome {
  std::string property;          // kAlwaysAssemblable or kEventuallyAssembled
  Verdict verdict = Verdict::Incomplete;
  std::optional<Counterexample> trace;  // with Violated: a path (always-assemblable) or a lasso
  std::string reason;            // with Violated: one sentence on what the trace shows
};

/// How fast the goal is reached, over the explored graph. Unset optionals:
/// not applicable (the goal is unreachable, or the graph is incomplete).
struct CompletionMetrics {
  bool computed = false;                        // the graph was complete
  std::optional<std::uint64_t> fewest_steps;    // shortest path to a goal state
  std::optional<std::uint32_t> fewest_rounds;   // parallel docking rounds on the best path to the goal
  std::optional<std::uint32_t> most_rounds;     // ... on the worst path that still reaches the goal
  bool almost_sure = false;                     // a uniformly random scheduler completes with probability 1
  double expected_steps = 0;                    // under that scheduler; +infinity unless almost_sure
  std::uint32_t iterations = 0;                 // Gauss-Seidel sweeps used
};

struct GraphStats {
  std::uint64_t states = 0;
  std::uint64_t edges = 0;
  std::uint64_t goal_states = 0;
  std::size_t graph_bytes = 0;                  // the CSR graph, the state table and per-state arrays
  double seconds = 0;
};

struct LivenessResult {
  std::vector<LivenessOutcome> outcomes;        // always-assemblable first, then eventually-assembled
  CompletionMetrics metrics;
  GraphStats stats;
  Fairness fairness = Fairness::Weak;
  bool exhausted = false;                       // the whole reachable graph was explored
  std::string incomplete_reason;                // set when a limit stopped the exploration
};

/// Explores `system` within the limits of `def` (max_states, max_memory_bytes,
/// time_limit_seconds; one thread) and decides what `what` asks. A limit
/// gives Incomplete for every property: a verdict is never guessed from a
/// partial graph.
LivenessResult check_liveness(const TransitionSystem& system, const CheckDef& def, const LivenessDef& what);

struct SafetyAndLiveness {
  CheckResult safety;       // def.properties, as breadth_first_search decides them
  LivenessResult liveness;
  /// LivenessDef::stop_when_decided stopped the search: every property is
  /// violated, the state count is that of the levels explored.
  bool stopped_when_decided = false;
  /// LivenessDef::symmetry was used: states and transitions are counted
  /// one per mirror orbit.
  bool up_to_symmetry = false;
};

/// One exploration for both (a sweep's case): the safety properties in
/// def.properties are decided on the liveness engine's breadth-first
/// exploration, single-threaded, with shortest counterexamples (the first
/// violation in breadth-first order, so of the same length as
/// breadth_first_search's, not always the same path), and the liveness
/// properties on the graph it keeps. When neither eventually-assembled nor
/// the metrics are asked, the graph keeps only its edges' targets; if
/// moreover no liveness trace is wanted, a dead end that is not a goal
/// refutes always-assemblable and the search keeps no more edges (same
/// verdicts and counts; see LivenessDef::stop_when_decided for stopping).
SafetyAndLiveness check_safety_and_liveness(const TransitionSystem& system, const CheckDef& def, const LivenessDef& what);

}  // namespace morphcheck::checker
