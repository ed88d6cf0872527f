#pragma once
// The report of `morphcheck sweep`: every case (shape x configuration) with
// its verdicts, as versioned JSON (`morphcheck-sweep` 1) that `morphcheck
// merge` reads back, a summary table per number of robots, and a markdown
// page for a CI job summary. JUnit XML is in junit_report.hpp.

#include <stdexcept>
#include <string>
#include <vector>

#include "morphcheck/checker/sweep.hpp"

namespace morphcheck::reports {

inline constexpr const char* kSweepFormat = "morphcheck-sweep";
/// Version 2 adds each case's `mirror_of` (version 1 reports read as having none).
/// Each case may carry `stopped_when_decided` (optional, false when absent: the case was explored whole).
/// Each case may carry `states_up_to_mirror` (optional, false when absent: every state was counted).
/// Version 3 adds `build` (the morphcheck that ran the shard; merge refuses shards of different builds).
inline constexpr int kSweepVersion = 3;

/// What was swept: identical in every shard of one sweep.
struct SweepMatrix {
  std::string shapes;                    // "max-robots N" or "file PATH"
  std::size_t shape_count = 0;           // shapes in the whole (unsharded) list
  std::vector<checker::SweepConfig> configs;  // in the order each shape runs them
  std::string properties;                // the --property list
  std::string fairness;
  friend bool operator==(const SweepMatrix&, const SweepMatrix&) = default;
};

struct SweepReport {
  SweepMatrix matrix;
  std::size_t shard_index = 0;           // 0-based; shard_count 1: the whole sweep
  std::size_t shard_count = 1;
  std::vector<checker::SweepCase> cases; // by shape index, then configuration
  double wall_seconds = 0;
  int jobs = 1;
  std::string build;                     // "morphcheck VERSION": which program ran it ("" before version 3)
};

struct SummaryRow {
  std::size_t robots = 0;
  std::size_t cases = 0;
  std::size_t checked = 0;               // searched (not condemned)
  std::size_t holds = 0;
  std::size_t violated = 0;
  std::size_t incomplete = 0;
  std::size_t condemned = 0;
  std::size_t errors = 0;
  std::uint64_t states = 0;
  double seconds = 0;                    // summed over the cases (CPU time of the checks)
};

/// Bad sweep JSON, or shards that do not make one sweep.
class SweepFormatError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<SummaryRow> summarize(const SweepReport& report);
std::string sweep_to_json(const SweepReport& report);
SweepReport sweep_from_json(const std::string& text, const std::string& where);
/// Joins the shards of one sweep into the report an unsharded run gives,
/// after proving that they partition the matrix: every shard once, the
/// same matrix and build, every case of the matrix exactly once and in its
/// shard, each case consistent in itself (status, verdicts, counts).
/// Throws SweepFormatError naming the first case that is not.
SweepReport merge_sweeps(const std::vector<SweepReport>& shards);
/// The per-n table, the condemned shapes and the failures, for a person.
std::string sweep_to_text(const SweepReport& report);
std::string sweep_to_markdown(const SweepReport& report);
/// 1 a violation or an error, else 3 if a case is incomplete, else 0.
/// Condemned shapes do not fail a sweep: they are reported, not hidden.
int exit_code_for(const SweepReport& report);

}  // namespace morphcheck::reports
