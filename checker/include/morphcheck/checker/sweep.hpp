#pragma once
// The engine side of `morphcheck sweep`: a case is one shape under one
// configuration; cases run on a pool of threads, one single-threaded check
// per task, and their results land in a fixed order whatever the number of
// jobs. Shards split the shape list deterministically, so that shards run on
// different machines merge into exactly the unsharded result.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "morphcheck/checker/result.hpp"

namespace morphcheck::checker {

/// One point of the configuration matrix, as the words the command line uses.
struct SweepConfig {
  std::string strategy;      // "single" or "multiple"
  std::string variant;       // "paper" or "hardened"
  std::string world;         // "exclusive" or "permissive"
  int free_robots = 1;
  std::string faults;        // one --faults value, e.g. "ir-loss"
  friend bool operator==(const SweepConfig&, const SweepConfig&) = default;
};
/// "multiple/hardened/exclusive/k2/ir-loss": a stable name for reports.
std::string config_name(const SweepConfig& c);

enum class CaseStatus : std::uint8_t {
  Holds,       // every property holds (after full exploration)
  Violated,    // some property is violated
  Incomplete,  // a limit stopped a search, nothing violated
  Condemned,   // the geometric pre-analysis rules the shape out for this strategy: no search
  Error,       // the model cannot represent the case (a model limitation): never a pass
};
std::string_view to_string(CaseStatus s);
/// nullopt for an unknown word.
std::optional<CaseStatus> parse_case_status(std::string_view word);

struct PropertyVerdict {
  std::string property;
  Verdict verdict = Verdict::Incomplete;
  friend bool operator==(const PropertyVerdict&, const PropertyVerdict&) = default;
};

struct SweepCase {
  std::size_t shape_index = 0;   // position in the whole (unsharded) shape list
  std::string sequence;          // the shape's symbol sequence ("" is the seed alone)
  std::size_t robots = 1;
  SweepConfig config;
  CaseStatus status = CaseStatus::Incomplete;
  std::vector<PropertyVerdict> verdicts;  // empty when condemned
  std::string property;          // Violated: the first violated property; Incomplete: the first incomplete one
  std::string reason;            // Violated, Condemned, Incomplete, Error: a short sentence
  std::string trace_file;        // Violated with --traces: where the counterexample is
  std::uint64_t states = 0;      // distinct states explored (safety search, or the liveness graph if larger)
  double seconds = 0;
  /// Not searched: the outcome is that of its mirror image, this sequence,
  /// under the same configuration (multiple entries; cli/sweep_mirror.hpp).
  /// Empty when the case was checked itself.
  std::string mirror_of;
  /// The search stopped once every property was violated (docs/checker.md,
  /// "Sweeps"): `states` counts the breadth-first levels explored up to then.
  bool stopped_when_decided = false;
  /// A self-mirror shape under multiple entries, searched up to its mirror
  /// image (docs/checker.md, "Sweeps"): `states` counts one state per
  /// mirror orbit.
  bool states_up_to_mirror = false;
};

/// A sweep's cases compare equal when everything but the timing agrees.
bool same_outcome(const SweepCase& a, const SweepCase& b);

/// Shape i of `count` belongs to shard `index` (0-based) of `shards` when
/// i mod shards == index: deterministic, and sizes differ by at most one.
std::vector<std::size_t> shard_of(std::size_t count, std::size_t index, std::size_t shards);

/// Runs task(i) for every i < count on `jobs` threads (at least 1); done(i)
/// is called after each task, one call at a time (for progress). A task's
/// exception is rethrown once every thread has stopped.
void run_pool(std::size_t count, int jobs, const std::function<void(std::size_t)>& task,
              const std::function<void(std::size_t)>& done);

}  // namespace morphcheck::checker
